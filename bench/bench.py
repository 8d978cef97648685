#!/usr/bin/env python3
"""ppfx against the tools users would pick instead, on the same machine, in one run, as ratios.

    python3 bench/bench.py [--quick] [--ppfx build/pp/ppfx] [--work build/bench] [--reps 3]
                           [--markdown FILE] [--json FILE] [--sections e2e,compute,...]

`make bench` installs the peers (bench/peers.sh), builds ppfx and runs the full benchmark (about 20 minutes on
a 2-core machine without a GPU); `make bench-quick` runs the quick mode (small images, one repetition, under a
minute), which CTest runs too (label "bench"). Peers that are not installed are left out with a message; the
exit status is 0 unless a ppfx command fails (a peer command that fails is reported and left out). Timings are
never judged: the goals are printed as met or not, nothing fails on them. docs/performance.md explains every
table, the mapping of each operation onto the peers, and one full run's results.

Every timed command is a whole process, started from here, with its output deleted before each run; the
repetitions go round robin over the tools so that a busy moment of the machine falls on all of them alike.
The table cells are "median (min)" in seconds unless a column says ms. "ratio" is ppfx's median over the fastest
peer's median.
"""

import argparse
import csv
import json
import math
import os
import platform
import re
import shlex
import shutil
import statistics
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SHARED = REPO.parent / "shared" / "data"
CHAINS = REPO / "bench" / "chains"
EFFECTS = REPO / "effects"


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def human_mp(w, h):
    return w * h / 1e6


# ---------------------------------------------------------------------------------------------------------------
# Small image files written and read here (the synthetic edge of the sigma check, the tiny start-up image).


def write_png_rgb(path, w, h, pixel):
    """An 8-bit RGB PNG; pixel(x, y) gives (r, g, b)."""
    raw = bytearray()
    for y in range(h):
        raw.append(0)
        for x in range(w):
            raw.extend(pixel(x, y))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw))))
        f.write(chunk(b"IEND", b""))


def read_png(path):
    """8-bit, non-interlaced PNG of colour type 0, 2, 4 or 6: (width, height, channels, bytes)."""
    data = Path(path).read_bytes()
    pos = 8
    idat = bytearray()
    w = h = depth = ctype = interlace = None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if tag == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat.extend(body)
        elif tag == b"IEND":
            break
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise ValueError(f"{path}: only 8-bit non-interlaced grey/RGB(A) PNGs are read here")
    raw = zlib.decompress(bytes(idat))
    stride = w * channels
    out = bytearray(h * stride)
    prev = bytearray(stride)
    i = 0
    for y in range(h):
        ftype = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if ftype == 1:
                line[x] = (line[x] + a) & 255
            elif ftype == 2:
                line[x] = (line[x] + b) & 255
            elif ftype == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[x] = (line[x] + pred) & 255
        out[y * stride:(y + 1) * stride] = line
        prev = line
    return w, h, channels, bytes(out)


def read_ppm(path):
    """Binary PPM (P6) or PGM (P5), 8-bit: (width, height, channels, bytes)."""
    data = Path(path).read_bytes()
    fields = []
    i = 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] not in (b"\n", b""):
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    i += 1
    channels = 3 if fields[0] == b"P6" else 1
    w, h = int(fields[1]), int(fields[2])
    if int(fields[3]) > 255:
        raise ValueError(f"{path}: 16-bit PPM")
    return w, h, channels, data[i:i + w * h * channels]


def image_size(path):
    """Width and height of a PNG or JPEG file, read from its header."""
    data = Path(path).read_bytes()[:1 << 20]
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return struct.unpack(">II", data[16:24])
    if data[:2] == b"\xff\xd8":
        i = 2
        while i < len(data):
            if data[i] != 0xFF:
                i += 1
                continue
            marker = data[i + 1]
            if marker in (0xC0, 0xC1, 0xC2):
                h, w = struct.unpack(">HH", data[i + 5:i + 9])
                return w, h
            (length,) = struct.unpack(">H", data[i + 2:i + 4])
            i += 2 + length
    raise ValueError(f"cannot read the size of {path}")


def edge_sigma(path):
    """The Gaussian sigma (pixels) of a blurred vertical step edge: the spread of the derivative of the middle
    row's profile (its second moment)."""
    w, h, ch, px = read_png(path) if str(path).endswith(".png") else read_ppm(path)
    y = h // 2
    c = 1 if ch >= 3 else 0
    prof = [px[(y * w + x) * ch + c] for x in range(w)]
    d = [prof[x + 1] - prof[x] for x in range(w - 1)]
    s = sum(d)
    if s <= 0:
        return float("nan")
    mu = sum((x + 0.5) * v for x, v in enumerate(d)) / s
    var = sum(((x + 0.5) - mu) ** 2 * v for x, v in enumerate(d)) / s
    return math.sqrt(max(var, 0.0))


# ---------------------------------------------------------------------------------------------------------------
# Statistics and tables


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def fmt_s(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.3f}" if x < 0.1 else f"{x:.2f}"


def fmt_ms(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.1f}" if x < 100 else f"{x:.0f}"


def fmt_ratio(x):
    if x is None or (isinstance(x, float) and (math.isnan(x) or math.isinf(x))):
        return "-"
    return f"{x:.2f}"


def cell(res):
    """'median (min)' of a result, or '-' / 'failed'."""
    if res is None:
        return "-"
    if res.get("error"):
        return "failed"
    return f"{fmt_s(res['median'])} ({fmt_s(res['min'])})"


def table(headers, rows):
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(lines)


def linear_fit(xs, ys):
    """Least squares y = a + b x: (a, b, the largest residual as a fraction of the largest y)."""
    n = len(xs)
    if n < 2:
        return float("nan"), float("nan"), float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else float("nan")
    a = my - b * mx
    worst = max(abs(y - (a + b * x)) for x, y in zip(xs, ys)) / max(ys)
    return a, b, worst


# ---------------------------------------------------------------------------------------------------------------
# Running commands


class Runner:
    def __init__(self):
        self.ppfx_errors = []
        self.peer_failures = []

    @staticmethod
    def run(cmd, env=None):
        argv = ["sh", "-c", cmd] if isinstance(cmd, str) else [str(c) for c in cmd]
        full_env = None
        if env:
            full_env = dict(os.environ)
            full_env.update(env)
        t0 = time.perf_counter()
        p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=full_env)
        return time.perf_counter() - t0, p.returncode, p.stderr.decode(errors="replace")

    @staticmethod
    def _clear(out):
        if out is None:
            return
        out = Path(out)
        if out.is_dir():
            for f in out.iterdir():
                if f.is_file():
                    f.unlink()
        elif out.exists():
            out.unlink()
        side = out.with_suffix(".cache")  # ImageMagick's MPC pixel file
        if out.suffix == ".mpc" and side.exists():
            side.unlink()

    @staticmethod
    def _size(out):
        if out is None:
            return None
        out = Path(out)
        if out.is_dir():
            return sum(f.stat().st_size for f in out.iterdir() if f.is_file())
        return out.stat().st_size if out.exists() else None

    def failed(self, label, tool, cmd, rc, err, why=None):
        text = " ".join(shlex.quote(str(c)) for c in cmd) if not isinstance(cmd, str) else cmd
        tail = "\n".join(l for l in err.strip().splitlines() if "OIIO DEBUG" not in l)[-600:]
        msg = f"{label}: {tool}: {why or f'exit {rc}'}: {text}\n    {tail}"
        if tool.startswith("ppfx"):
            self.ppfx_errors.append(msg)
            log("ERROR " + msg)
        else:
            self.peer_failures.append(msg)
            log("peer left out: " + msg)

    def measure(self, label, cases, reps, warmup=True):
        """cases: list of dicts {tool, cmd, out, env}; warmup: True (an untimed first run of every command, which
        also checks it), "ppfx" (only for ppfx, whose first run fills Mesa's shader cache; a peer's first timed run
        checks it) or False. Returns {tool: result}."""
        results = {}
        live = []
        for c in cases:
            res = {"cmd": c["cmd"] if isinstance(c["cmd"], str) else " ".join(str(x) for x in c["cmd"]),
                   "times": [], "error": None}
            results[c["tool"]] = res
            if warmup is True or (warmup == "ppfx" and c["tool"].startswith("ppfx")):
                self._clear(c.get("out"))
                _, rc, err = self.run(c["cmd"], c.get("env"))
                if rc != 0 or (c.get("out") is not None and self._size(c["out"]) in (None, 0)):
                    res["error"] = f"exit {rc}" if rc else "no output"
                    self.failed(label, c["tool"], c["cmd"], rc, err, None if rc else "no output written")
                    continue
            live.append(c)
        for _ in range(reps):
            for c in list(live):
                res = results[c["tool"]]
                self._clear(c.get("out"))
                t, rc, err = self.run(c["cmd"], c.get("env"))
                if rc != 0 or (c.get("out") is not None and self._size(c["out"]) in (None, 0)):
                    res["error"] = f"exit {rc}" if rc else "no output"
                    self.failed(label, c["tool"], c["cmd"], rc, err, None if rc else "no output written")
                    live.remove(c)
                    continue
                res["times"].append(t)
        for c in cases:
            res = results[c["tool"]]
            if res["times"] and not res["error"]:
                res["median"] = median(res["times"])
                res["min"] = min(res["times"])
                res["size"] = self._size(c.get("out"))
            elif not res["error"]:
                res["error"] = "not run"
        ok = ", ".join(f"{t} {fmt_s(r['median'])}" for t, r in results.items() if not r.get("error"))
        log(f"  {label}: {ok}")
        return results


def fastest_peer(results, exclude=()):
    best = None
    for tool, r in results.items():
        if tool.startswith("ppfx") or tool in exclude or r.get("error") or "median" not in r:
            continue
        if best is None or r["median"] < results[best]["median"]:
            best = tool
    return best


# ---------------------------------------------------------------------------------------------------------------
# The peers


PEER_NAMES = ("vips", "magick", "oiiotool", "ffmpeg", "pfstools")


class Peers:
    def __init__(self, ppfx, allowed):
        """allowed: the peers to look for (PEER_NAMES or fewer); one not installed is left out."""
        self.ppfx = str(ppfx)

        def finder(peer):
            return shutil.which if peer in allowed else (lambda _name: None)

        w = finder("vips")
        self.vips = w("vips")
        self.magick = None
        self.mogrify = None
        w = finder("magick")
        if w("magick"):
            self.magick, self.mogrify = [w("magick")], [w("magick"), "mogrify"]
        else:
            for conv, mog in (("convert-im6.q16", "mogrify-im6.q16"), ("convert-im7.q16", "mogrify-im7.q16"),
                              ("convert", "mogrify")):
                if w(conv):
                    self.magick = [w(conv)]
                    self.mogrify = [w(mog)] if w(mog) else None
                    break
        self.oiiotool = finder("oiiotool")("oiiotool")
        self.ffmpeg = finder("ffmpeg")("ffmpeg")
        w = finder("pfstools")
        pfs = [w(n) for n in ("pfsin", "pfstmo_reinhard02", "pfsoutimgmagick", "pfsoutexr", "pfstag")]
        self.pfs = all(pfs)
        self.strace = shutil.which("strace")
        self.im_exr = False
        if self.magick:
            out = subprocess.run(self.magick + ["-list", "format"], capture_output=True, text=True).stdout
            self.im_exr = re.search(r"^\s*EXR\*?\s+EXR\s+rw", out, re.M) is not None

    def names(self):
        have = []
        for name, ok in (("vips", self.vips), ("magick", self.magick), ("oiiotool", self.oiiotool),
                         ("ffmpeg", self.ffmpeg), ("pfstools", self.pfs)):
            have.append((name, bool(ok)))
        return have

    def versions(self):
        def first_line(cmd):
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
                lines = [l for l in (p.stdout + p.stderr).splitlines() if l.strip() and "DEBUG" not in l]
                return lines[0].strip() if lines else "?"
            except (OSError, subprocess.TimeoutExpired):
                return "?"

        def deb(pkg):
            try:
                p = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True, text=True)
                return p.stdout.strip() or None
            except OSError:
                return None

        v = {}
        if self.vips:
            v["vips"] = first_line([self.vips, "--version"])
        if self.magick:
            v["magick"] = re.sub(r"^Version:\s*", "", first_line(self.magick + ["-version"]))
            v["magick"] = re.sub(r"\s+https?://\S+.*$", "", v["magick"])
        if self.oiiotool:
            v["oiiotool"] = "oiiotool " + first_line([self.oiiotool, "--version"])
        if self.ffmpeg:
            v["ffmpeg"] = re.sub(r"\s+Copyright.*$", "", first_line([self.ffmpeg, "-version"]))
        if self.pfs:
            v["pfstools"] = "pfstools " + (deb("pfstools") or "?") + ", pfstmo " + (deb("pfstmo") or "?")
        return v


SEPIA = [[0.393, 0.769, 0.189], [0.349, 0.686, 0.168], [0.272, 0.534, 0.131]]
LUMA = [0.2125, 0.7154, 0.0721]  # Monochrome.pp's LuminanceConvert (Rec. 709)


def ff_mixer(m):
    """ffmpeg's colorchannelmixer for a 3x3 matrix: rr:rg:rb:ra:gr:gg:gb:ga:br:bg:bb."""
    vals = []
    for r in range(3):
        vals += [m[r][0], m[r][1], m[r][2]] + ([0] if r < 2 else [])
    return "colorchannelmixer=" + ":".join(str(v) for v in vals)


FF_SEPIA = ff_mixer(SEPIA)
FF_GRAY = ff_mixer([LUMA, LUMA, LUMA])
FF_TONEMAP_LDR = "format=gbrpf32le,tonemap=reinhard:desat=0,zscale=tin=linear:t=iec61966-2-1,format=rgb24"
FF_TONEMAP_EXR = "format=gbrpf32le,tonemap=reinhard:desat=0"


# What each operation is, per tool. chain: ppfx's chain file; fmt: its TextureFormat; sigma: the blur's sigma.
OPS = {
    "invert": {"chain": EFFECTS / "Inverse.pp", "fmt": "R8G8B8"},
    "grayscale": {"chain": EFFECTS / "Monochrome.pp", "fmt": "R8G8B8"},
    "sepia": {"chain": EFFECTS / "Sepia.pp", "fmt": "R8G8B8"},
    "blur-s2": {"chain": CHAINS / "GaussianBlurSigma2.pp", "fmt": "R8G8B8", "sigma": 2.0, "oiio": "9x9"},
    "blur-s8": {"chain": EFFECTS / "Blur.pp", "fmt": "R8G8B8", "sigma": 8.1, "oiio": None},
    "bloom": {"chain": EFFECTS / "Bloom.pp", "fmt": "R8G8B8"},
    "tonemap": {"chain": CHAINS / "ReinhardGlobal.pp", "fmt": "R32G32B32A32F"},
}
OP_TITLES = {
    "invert": "invert",
    "grayscale": "grayscale",
    "sepia": "sepia",
    "blur-s2": "Gaussian blur sigma 2",
    "blur-s8": "blur sigma ~8 (Blur.pp)",
    "bloom": "bloom",
    "tonemap": "tone map (Reinhard 2002)",
}
# Peers shown for context but not counted in the ratio: ffmpeg's tonemap=reinhard is L / (1 + L) without the
# 2002 operator's log-average key.
CONTEXT_ONLY = {"tonemap": ("ffmpeg",)}


class Commands:
    def __init__(self, peers, work):
        self.p = peers
        self.work = work
        self.sepia_mat = work / "sepia.mat"
        self.sepia_mat.write_text("3 3\n" + "\n".join(" ".join(str(v) for v in row) for row in SEPIA) + "\n")
        self.tmp = work / "tmp"
        self.tmp.mkdir(parents=True, exist_ok=True)

    # -- per tool output options
    @staticmethod
    def vips_out(out, fmt):
        return str(out) + ("[Q=95]" if fmt == "jpg" else "")

    @staticmethod
    def im_opts(fmt):
        return ["-quality", "95"] if fmt == "jpg" else []

    @staticmethod
    def oiio_opts(fmt):
        if fmt == "jpg":
            return ["--compression", "jpeg:95"]
        if fmt == "exr":
            return ["-d", "half", "--compression", "zip"]
        if fmt == "tif":
            return ["--compression", "none"]
        return []

    @staticmethod
    def ff_opts(fmt):
        if fmt == "jpg":
            return ["-q:v", "2", "-frames:v", "1"]
        if fmt == "exr":
            return ["-c:v", "exr", "-format", "half", "-compression", "zip16", "-pix_fmt", "gbrpf32le",
                    "-frames:v", "1"]
        return ["-frames:v", "1"]

    def ppfx(self, chain, inp, out, extra=()):
        return [self.p.ppfx, "apply", str(chain), "-i", str(inp), "-o", str(out), "-q", *extra]

    # -- one image, end to end: {tool: cmd}; fmt is the input's and output's type (tone mapping: the output's)
    def e2e(self, op, fmt, inp, odir, w, h):
        p = self.p
        o = lambda tool: odir / f"{op}-{tool}.{fmt}"
        # An HDR input would get a 16-bit PNG by default; the peers write 8 bits, and so does ppfx here.
        extra = ["--depth", "8"] if op == "tonemap" and fmt == "png" else []
        cmds = {"ppfx": (self.ppfx(OPS[op]["chain"], inp, o("ppfx"), extra), o("ppfx"))}
        ldr_in = fmt in ("png", "jpg")
        M = p.magick
        im_ok = M and (ldr_in or p.im_exr)
        ff_in = ["-v", "error", "-y", "-i", str(inp)]
        if op == "invert":
            if p.vips and ldr_in:
                cmds["vips"] = [p.vips, "invert", inp, self.vips_out(o("vips"), fmt)]
            if im_ok:
                cmds["magick"] = M + [inp, "-negate", *self.im_opts(fmt), o("magick")]
            if p.oiiotool:
                cmds["oiiotool"] = [p.oiiotool, inp, "--invert", *self.oiio_opts(fmt), "-o", o("oiiotool")]
            if p.ffmpeg and ldr_in:  # negate has no float path: ffmpeg would quantize an EXR to 8 bits
                cmds["ffmpeg"] = [p.ffmpeg, *ff_in, "-vf", "negate", *self.ff_opts(fmt), o("ffmpeg")]
        elif op == "grayscale":
            if p.vips and ldr_in:
                cmds["vips"] = [p.vips, "colourspace", inp, self.vips_out(o("vips"), fmt), "b-w"]
            if im_ok:
                cmds["magick"] = M + [inp, "-colorspace", "Gray", *self.im_opts(fmt), o("magick")]
            if p.oiiotool:
                cmds["oiiotool"] = [p.oiiotool, inp, "--chsum:weight=" + ",".join(str(v) for v in LUMA),
                                    *self.oiio_opts(fmt), "-o", o("oiiotool")]
            if p.ffmpeg:
                cmds["ffmpeg"] = [p.ffmpeg, *ff_in, "-vf", FF_GRAY, *self.ff_opts(fmt), o("ffmpeg")]
        elif op == "sepia":
            if p.vips and ldr_in:
                cmds["vips"] = [p.vips, "recomb", inp, self.vips_out(o("vips"), fmt), self.sepia_mat]
            if im_ok:
                cmds["magick"] = M + [inp, "-sepia-tone", "80%", *self.im_opts(fmt), o("magick")]
            if p.oiiotool:
                cmds["oiiotool"] = [p.oiiotool, inp, "--ccmatrix:transpose=1",
                                    ",".join(str(v) for row in SEPIA for v in row), *self.oiio_opts(fmt),
                                    "-o", o("oiiotool")]
            if p.ffmpeg:
                cmds["ffmpeg"] = [p.ffmpeg, *ff_in, "-vf", FF_SEPIA, *self.ff_opts(fmt), o("ffmpeg")]
        elif op in ("blur-s2", "blur-s8"):
            s = OPS[op]["sigma"]
            for tool, cmd in self.blur(s, OPS[op]["oiio"], inp, fmt, o).items():
                cmds[tool] = cmd
        elif op == "bloom":
            for tool, cmd in self.bloom(inp, fmt, o, w, h).items():
                cmds[tool] = cmd
        elif op == "tonemap":
            if p.pfs:
                q = shlex.quote
                if fmt == "exr":
                    writer = f"pfsoutexr {q(str(o('pfstools')))}"
                else:
                    opts = "--bit-depth 8" if fmt == "png" else "--quality 95"
                    writer = f"pfsoutimgmagick --srgb {opts} {q(str(o('pfstools')))}"
                cmds["pfstools"] = (f"pfsin {q(str(inp))} | pfstmo_reinhard02 | {writer}", o("pfstools"))
            if p.ffmpeg:
                vf = FF_TONEMAP_EXR if fmt == "exr" else FF_TONEMAP_LDR
                cmds["ffmpeg"] = [p.ffmpeg, *ff_in, "-vf", vf, *self.ff_opts(fmt), o("ffmpeg")]
        out = {}
        for tool, v in cmds.items():
            if isinstance(v, tuple):
                out[tool] = v
            else:
                out[tool] = (v, o(tool))
        return out

    def blur(self, sigma, oiio_size, inp, fmt, o):
        p = self.p
        ldr_in = fmt in ("png", "jpg")
        cmds = {}
        if p.vips and ldr_in:
            # vips' default --min-ampl 0.2 truncates the kernel to an effective sigma of 0.8 s; 0.01 gives s.
            cmds["vips"] = [p.vips, "gaussblur", inp, self.vips_out(o("vips"), fmt), str(sigma), "--min-ampl", "0.01"]
        if p.magick and (ldr_in or p.im_exr):
            # -blur is ImageMagick's separable Gaussian (-gaussian-blur the 2D one, slower, same result)
            cmds["magick"] = p.magick + [inp, "-blur", f"0x{sigma}", *self.im_opts(fmt), o("magick")]
        if p.oiiotool and oiio_size:
            cmds["oiiotool"] = [p.oiiotool, inp, "--blur", oiio_size, *self.oiio_opts(fmt), "-o", o("oiiotool")]
        if p.ffmpeg:
            cmds["ffmpeg"] = [p.ffmpeg, "-v", "error", "-y", "-i", str(inp), "-vf", f"gblur=sigma={sigma}",
                              *self.ff_opts(fmt), o("ffmpeg")]
        return cmds

    def bloom(self, inp, fmt, o, w, h, raw=False):
        """What a user composes for Bloom.pp: an eighth-size box average, a bright pass that keeps (c - 0.8) * 2
        (Bloom.pp's curve passes a channel above about 0.80 and, with its 1.2^4 gain, peaks near 0.38), a Gaussian
        of sigma 2.83 there (Bloom.pp: two H+V pairs of sigma 2 at 1/8 size), a bilinear magnification, added."""
        p = self.p
        ldr_in = fmt in ("png", "jpg", "v", "mpc", "rgb")
        q = lambda x: shlex.quote(str(x))
        cmds = {}
        if p.magick and (ldr_in or p.im_exr):
            cmds["magick"] = p.magick + [inp, "(", "+clone", "-scale", "12.5%", "-level", "80%,100%",
                                         "-evaluate", "multiply", "0.4", "-blur", "0x2.83", "-resize", "800%",
                                         ")", "-compose", "plus", "-composite", *self.im_opts(fmt), o("magick")]
        if p.vips and ldr_in:
            t = self.tmp
            v = q(p.vips)
            final = o("vips") if raw else self.vips_out(o("vips"), fmt)
            cmds["vips"] = " && ".join([
                f"{v} shrink {q(inp)} {q(t / 'b1.v')} 8 8",
                f"{v} linear --uchar -- {q(t / 'b1.v')} {q(t / 'b2.v')} 2 -408",
                f"{v} gaussblur {q(t / 'b2.v')} {q(t / 'b3.v')} 2.83 --min-ampl 0.01",
                f"{v} resize {q(t / 'b3.v')} {q(t / 'b4.v')} 8 --kernel linear",
                f"{v} add {q(inp)} {q(t / 'b4.v')} {q(t / 'b5.v')}",
                f"{v} cast {q(t / 'b5.v')} {q(final)} uchar"])
        if p.oiiotool:
            cmds["oiiotool"] = [p.oiiotool, inp, "--dup", "--resize", f"{max(w // 8, 1)}x{max(h // 8, 1)}",
                                "--subc", "0.8", "--mulc", "2", "--clamp:min=0", "--blur", "13x13",
                                "--resize", f"{w}x{h}", "--add", *self.oiio_opts(fmt), "-o", o("oiiotool")]
        if p.ffmpeg and ldr_in:  # lutrgb is 8-bit only
            lut = "clip((val-204)*2\\,0\\,255)"
            graph = (f"[0:v]format=gbrp,split[a][b];[b]scale=iw/8:ih/8:flags=area,lutrgb=r={lut}:g={lut}:b={lut},"
                     f"gblur=sigma=2.83,scale=iw*8:ih*8:flags=bilinear[g];[a][g]blend=all_mode=addition,format=rgb24")
            if raw:
                cmds["ffmpeg"] = [p.ffmpeg, "-v", "error", "-y", *self.ff_raw_in(w, h), str(inp),
                                  "-filter_complex", graph, "-f", "rawvideo", "-pix_fmt", "rgb24", o("ffmpeg")]
            else:
                cmds["ffmpeg"] = [p.ffmpeg, "-v", "error", "-y", "-i", str(inp), "-filter_complex", graph,
                                  *self.ff_opts(fmt), o("ffmpeg")]
        return cmds

    @staticmethod
    def ff_raw_in(w, h, pix="rgb24"):
        return ["-f", "rawvideo", "-pix_fmt", pix, "-s", f"{w}x{h}", "-i"]

    # -- compute only: each peer with its own uncompressed format in and out, and its plain copy
    def raw(self, op, raw, odir, w, h):
        """{tool: (op cmd, copy cmd, out)} for the formats in raw: v (vips), mpc (ImageMagick), tif (uncompressed,
        oiiotool), rgb (ffmpeg rawvideo); pfs and gbrpf32 for tone mapping."""
        p = self.p
        res = {}
        o = lambda tool, ext: odir / f"raw-{op}-{tool}.{ext}"
        ffi = lambda pix="rgb24": [p.ffmpeg, "-v", "error", "-y", *self.ff_raw_in(w, h, pix)]
        if op == "tonemap":
            if p.pfs and raw.get("pfs"):
                out = o("pfstools", "pfs")
                q = lambda x: shlex.quote(str(x))
                res["pfstools"] = (f"pfstmo_reinhard02 < {q(raw['pfs'])} > {q(out)}",
                                   f"pfstag --set BENCH=1 < {q(raw['pfs'])} > {q(out)}", out)
            if p.ffmpeg and raw.get("gbrpf32"):
                out = o("ffmpeg", "raw")
                tail = ["-f", "rawvideo", "-pix_fmt", "gbrpf32le", out]
                res["ffmpeg"] = (ffi("gbrpf32le") + [raw["gbrpf32"], "-vf", "tonemap=reinhard:desat=0", *tail],
                                 ffi("gbrpf32le") + [raw["gbrpf32"], *tail], out)
            return res
        if op == "bloom":
            for tool, ext, key in (("vips", "v", "v"), ("magick", "mpc", "mpc"), ("oiiotool", "tif", "tif"),
                                   ("ffmpeg", "rgb", "rgb")):
                if not raw.get(key):
                    continue
                cmds = self.bloom(raw[key], ext, lambda t, e=ext: o(t, e), w, h, raw=True)
                if tool in cmds:
                    res[tool] = (cmds[tool], self._raw_copy(tool, raw[key], o(tool, ext), w, h), o(tool, ext))
            return res
        vf = {"invert": "negate", "grayscale": FF_GRAY, "sepia": FF_SEPIA,
              "blur-s2": "gblur=sigma=2.0", "blur-s8": "gblur=sigma=8.1"}[op]
        if p.vips and raw.get("v"):
            out = o("vips", "v")
            args = {"invert": ["invert", raw["v"], out], "grayscale": ["colourspace", raw["v"], out, "b-w"],
                    "sepia": ["recomb", raw["v"], out, self.sepia_mat],
                    "blur-s2": ["gaussblur", raw["v"], out, "2", "--min-ampl", "0.01"],
                    "blur-s8": ["gaussblur", raw["v"], out, "8.1", "--min-ampl", "0.01"]}[op]
            res["vips"] = ([p.vips, *args], self._raw_copy("vips", raw["v"], out, w, h), out)
        if p.magick and raw.get("mpc"):
            out = o("magick", "mpc")
            args = {"invert": ["-negate"], "grayscale": ["-colorspace", "Gray"], "sepia": ["-sepia-tone", "80%"],
                    "blur-s2": ["-blur", "0x2.0"], "blur-s8": ["-blur", "0x8.1"]}[op]
            res["magick"] = (p.magick + [raw["mpc"], *args, out], self._raw_copy("magick", raw["mpc"], out, w, h),
                             out)
        if p.oiiotool and raw.get("tif") and not (op == "blur-s8"):
            out = o("oiiotool", "tif")
            args = {"invert": ["--invert"], "grayscale": ["--chsum:weight=" + ",".join(str(v) for v in LUMA)],
                    "sepia": ["--ccmatrix:transpose=1", ",".join(str(v) for row in SEPIA for v in row)],
                    "blur-s2": ["--blur", "9x9"]}[op]
            res["oiiotool"] = ([p.oiiotool, raw["tif"], *args, "--compression", "none", "-o", out],
                               self._raw_copy("oiiotool", raw["tif"], out, w, h), out)
        if p.ffmpeg and raw.get("rgb"):
            out = o("ffmpeg", "rgb")
            tail = ["-f", "rawvideo", "-pix_fmt", "rgb24", out]
            res["ffmpeg"] = (ffi() + [raw["rgb"], "-vf", vf, *tail], self._raw_copy("ffmpeg", raw["rgb"], out, w, h),
                             out)
        return res

    def _raw_copy(self, tool, inp, out, w, h):
        p = self.p
        if tool == "vips":
            return [p.vips, "copy", inp, out]
        if tool == "magick":
            return p.magick + [inp, out]
        if tool == "oiiotool":
            return [p.oiiotool, inp, "--compression", "none", "-o", out]
        if tool == "ffmpeg":
            return [p.ffmpeg, "-v", "error", "-y", *self.ff_raw_in(w, h), inp, "-f", "rawvideo", "-pix_fmt",
                    "rgb24", out]
        raise ValueError(tool)


# ---------------------------------------------------------------------------------------------------------------
# Inputs


class Inputs:
    def __init__(self, work, peers, ppfx, quick):
        """The full run takes its photo and HDR image from ../shared/data when it is there (a 12.5 MP photo, a real
        HDR scene), else from tests/data; the quick mode always from tests/data (768x512)."""
        self.dir = work / "inputs"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.p = peers
        self.ppfx = str(ppfx)
        shared_photo = SHARED / "ldr" / "photos" / "sky_ultrahdr.jpg"
        shared_hdr = SHARED / "hdr" / "openexr-images" / "ScanLines" / "MtTamWest.exr"
        use_shared = not quick and shared_photo.exists() and shared_hdr.exists()
        self.photo_src = shared_photo if use_shared else REPO / "tests" / "data" / "sample.png"
        self.hdr_src = shared_hdr if use_shared else REPO / "tests" / "data" / "sample-hdr.exr"
        self.photo_src_size = image_size(self.photo_src)

    def describe(self):
        rel = lambda p: os.path.relpath(p, REPO)
        return (f"photo: {rel(self.photo_src)} ({self.photo_src_size[0]}x{self.photo_src_size[1]}), scaled to cover "
                f"and centre-cropped; HDR: {rel(self.hdr_src)}, stretched")

    @staticmethod
    def _ok(cmd):
        p = subprocess.run([str(c) for c in cmd], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        return p.returncode == 0

    def can_resize(self):
        return bool(self.p.vips or self.p.oiiotool or self.p.magick)

    def master(self, w, h):
        """The photo as a w x h PNG (or None when no tool here can scale it and the size is not the source's)."""
        out = self.dir / f"photo-{w}x{h}.png"
        if out.exists():
            return out
        sw, sh = self.photo_src_size
        if (sw, sh) == (w, h) and self.photo_src.suffix == ".png":
            shutil.copyfile(self.photo_src, out)
            return out
        src = self.photo_src
        if self.p.vips and self._ok([self.p.vips, "thumbnail", src, out, str(w), "--height", str(h),
                                     "--crop", "centre", "--size", "both"]):
            return out
        scale = max(w / sw, h / sh)
        rw, rh = max(w, math.ceil(sw * scale)), max(h, math.ceil(sh * scale))
        if self.p.oiiotool and self._ok([self.p.oiiotool, src, "--resize", f"{rw}x{rh}", "--cut",
                                         f"{w}x{h}+{(rw - w) // 2}+{(rh - h) // 2}", "-o", out]):
            return out
        if self.p.magick and self._ok(self.p.magick + [src, "-resize", f"{w}x{h}^", "-gravity", "center",
                                                       "-extent", f"{w}x{h}", out]):
            return out
        return None

    def identity(self, inp, out, extra=()):
        """Re-encode with ppfx itself (Inverse at EffectWeight 0 is the identity)."""
        return self._ok([self.ppfx, "apply", EFFECTS / "Inverse.pp", "--set", "ColorInverse.EffectWeight=0",
                         "-i", inp, "-o", out, "-q", *extra])

    def photo(self, w, h, ext):
        """The w x h photo as png, jpg (quality 95) or exr (linear half, ZIP); or its raw forms v, mpc, tif
        (uncompressed), rgb (bare RGB bytes). None when it cannot be made here."""
        m = self.master(w, h)
        if m is None:
            return None
        if ext == "png":
            return m
        out = self.dir / f"photo-{w}x{h}{'-raw' if ext == 'tif' else ''}.{ext}"
        if out.exists():
            return out
        p = self.p
        ok = False
        if ext == "jpg":
            ok = (p.vips and self._ok([p.vips, "copy", m, f"{out}[Q=95]"])) or self.identity(
                m, out, ["--jpeg-quality", "95"])
        elif ext == "exr":
            ok = (p.oiiotool and self._ok([p.oiiotool, m, "--colorconvert", "sRGB", "linear", "-d", "half",
                                           "--compression", "zip", "-o", out])) or self.identity(m, out)
        elif ext == "v":
            ok = p.vips and self._ok([p.vips, "copy", m, out])
        elif ext == "mpc":
            ok = p.magick and self._ok(p.magick + [m, out])
        elif ext == "tif":
            ok = (p.vips and self._ok([p.vips, "copy", m, f"{out}[compression=none]"])) or (
                p.oiiotool and self._ok([p.oiiotool, m, "--compression", "none", "-o", out]))
        elif ext == "rgb":
            ppm = self.dir / f"photo-{w}x{h}.ppm"
            if (p.vips and self._ok([p.vips, "copy", m, ppm])) or (p.magick and self._ok(p.magick + [m, ppm])):
                pw, ph, ch, px = read_ppm(ppm)
                if (pw, ph, ch) == (w, h, 3):
                    out.write_bytes(px)
                    ok = True
                ppm.unlink()
        return out if ok and out.exists() else None

    def hdr(self, w, h, ext="exr"):
        """The HDR image as a w x h linear half EXR, or its raw forms pfs (a pfstools stream) and gbrpf32 (ffmpeg's
        planar float); None without oiiotool. Negative values of the filter's ringing are clamped to 0: pfstmo's
        log-average takes the log of each luminance and turns the whole picture black on a single negative one."""
        out = self.dir / f"hdr-{w}x{h}.exr"
        if not out.exists():
            if not (self.p.oiiotool and self._ok([self.p.oiiotool, self.hdr_src, "--ch", "R,G,B", "--resize",
                                                  f"{w}x{h}", "--clamp:min=0", "-d", "half", "--compression", "zip",
                                                  "-o", out])):
                return None
        if ext == "exr":
            return out
        raw = self.dir / f"hdr-{w}x{h}.{ext}"
        if raw.exists():
            return raw
        q = lambda x: shlex.quote(str(x))
        if ext == "pfs" and self.p.pfs:
            subprocess.run(f"pfsin {q(out)} > {q(raw)}", shell=True, stderr=subprocess.DEVNULL)
        elif ext == "gbrpf32" and self.p.ffmpeg:
            self._ok([self.p.ffmpeg, "-v", "error", "-y", "-i", out, "-f", "rawvideo", "-pix_fmt", "gbrpf32le", raw])
        return raw if raw.exists() and raw.stat().st_size > 0 else None

    def batch(self, n, w, h, from_size):
        """n JPEGs (quality 95) of w x h, different crops of the photo at from_size: (folder, w, h). Without a
        tool that crops, n copies of the photo at from_size."""
        d = self.dir / f"batch-{n}x{w}x{h}"
        if d.exists() and len(list(d.glob("*.jpg"))) == n:
            return d, w, h
        if not (self.p.vips or self.p.magick or self.p.oiiotool):
            d = self.dir / f"batch-{n}-copies"
            d.mkdir(parents=True, exist_ok=True)
            one = self.photo(*from_size, "jpg")
            if one is None:
                return None
            for i in range(n):
                shutil.copyfile(one, d / f"{i:03d}.jpg")
            return (d, *from_size)
        d.mkdir(parents=True, exist_ok=True)
        m = self.master(*from_size)
        fw, fh = from_size
        p = self.p
        src = m
        if p.vips and m is not None:
            src = self.dir / f"photo-{fw}x{fh}.v"
            if not src.exists():
                self._ok([p.vips, "copy", m, src])
        for i in range(n):
            x = (i * 97) % max(fw - w + 1, 1)
            y = (i * 53) % max(fh - h + 1, 1)
            out = d / f"{i:03d}.jpg"
            ok = False
            if m is not None:
                if p.vips:
                    ok = self._ok([p.vips, "crop", src, f"{out}[Q=95]", str(x), str(y), str(w), str(h)])
                elif p.magick:
                    ok = self._ok(p.magick + [m, "-crop", f"{w}x{h}+{x}+{y}", "+repage", "-quality", "95", out])
                elif p.oiiotool:
                    ok = self._ok([p.oiiotool, m, "--cut", f"{w}x{h}+{x}+{y}", "--compression", "jpeg:95",
                                   "-o", out])
            if not ok:
                return None
        return d, w, h


# ---------------------------------------------------------------------------------------------------------------
# The benchmark


class Bench:
    def __init__(self, args):
        self.args = args
        self.quick = args.quick
        self.ppfx = Path(args.ppfx).resolve()
        self.work = Path(args.work).resolve()
        self.work.mkdir(parents=True, exist_ok=True)
        allowed = set() if args.no_peers else set(args.peers.split(",")) if args.peers else set(PEER_NAMES)
        self.peers = Peers(self.ppfx, allowed)
        self.cmds = Commands(self.peers, self.work)
        self.inputs = Inputs(self.work, self.peers, self.ppfx, args.quick)
        self.r = Runner()
        self.reps = args.reps if args.reps else (1 if self.quick else 3)
        self.md = []
        self.data = {"mode": "quick" if self.quick else "full", "reps": self.reps}
        self.goals = []
        if self.quick:
            self.size = (640, 360) if self.inputs.can_resize() else tuple(self.inputs.photo_src_size)
        else:
            self.size = (3840, 2160)
        self.out = self.work / "out"
        self.out.mkdir(parents=True, exist_ok=True)

    def add(self, text=""):
        self.md.append(text)

    # ---- machine and tools
    def section_machine(self):
        def read(path):
            try:
                return Path(path).read_text()
            except OSError:
                return ""

        cpu = re.search(r"^model name\s*:\s*(.+)$", read("/proc/cpuinfo"), re.M)
        mem = re.search(r"^MemTotal:\s*(\d+)", read("/proc/meminfo"), re.M)
        osname = re.search(r'^PRETTY_NAME="?([^"\n]+)', read("/etc/os-release"), re.M)
        gpu = "?"
        p = subprocess.run([str(self.ppfx), "explain", str(EFFECTS / "Inverse.pp"), "--size", "16x16"],
                           capture_output=True, text=True)
        m = re.search(r"^gpu: (.+)$", p.stdout, re.M)
        if m:
            gpu = m.group(1)
        elif p.returncode != 0:
            self.r.ppfx_errors.append("ppfx explain failed (no GL context?): " + p.stderr.strip()[-400:])
        cache = self.mesa_cache_dir()
        mesa = None
        if shutil.which("dpkg-query"):
            mesa = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libgl1-mesa-dri"], capture_output=True,
                                  text=True).stdout.strip() or None
        label = self.args.ppfx_label
        if not label:
            rev = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                                 text=True).stdout.strip()
            dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                                   capture_output=True, text=True).stdout.strip()
            label = (rev or "?") + (" plus uncommitted changes" if dirty else "")
        machine = {
            "ppfx": label,
            "mesa": mesa,
            "cpu": cpu.group(1).strip() if cpu else platform.processor(),
            "cores": os.cpu_count(),
            "memory_gib": round(int(mem.group(1)) / 1024 / 1024, 1) if mem else None,
            "os": osname.group(1) if osname else platform.platform(),
            "kernel": platform.release(),
            "gl": gpu,
            "load_start": os.getloadavg(),
            "mesa_cache": {"dir": "~/" + os.path.relpath(cache, Path.home()) if str(cache).startswith(
                str(Path.home())) else str(cache), "exists": cache.exists(),
                "mib": round(self.du(cache) / 2 ** 20, 1) if cache.exists() else 0},
        }
        self.data["machine"] = machine
        self.data["tools"] = self.peers.versions()
        self.add(f"## Machine and tools ({self.data['mode']} mode, {self.reps} repetition(s) per command)")
        self.add()
        self.add(f"- CPU: {machine['cpu']}, {machine['cores']} cores; {machine['memory_gib']} GiB; {machine['os']}, "
                 f"Linux {machine['kernel']}")
        self.add(f"- GL: {machine['gl']}" + (f", Mesa {mesa}" if mesa else ""))
        self.add(f"- ppfx: {label}")
        self.add(f"- load average at the start: {', '.join(f'{x:.2f}' for x in machine['load_start'])}")
        mc = machine["mesa_cache"]
        self.add(f"- Mesa shader cache: {mc['dir']} ({'present, ' + str(mc['mib']) + ' MiB' if mc['exists'] else 'absent'}"
                 f" at the start)")
        for name, have in self.peers.names():
            v = self.data["tools"].get(name)
            self.add(f"- {name}: {v if have else 'left out (not installed, or not selected)'}")
        self.add(f"- inputs: {self.inputs.describe()}")
        self.add()

    @staticmethod
    def mesa_cache_dir():
        if os.environ.get("MESA_SHADER_CACHE_DIR"):
            return Path(os.environ["MESA_SHADER_CACHE_DIR"])
        base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
        return base / "mesa_shader_cache"

    @staticmethod
    def du(path):
        total = 0
        for root, _, files in os.walk(path):
            for f in files:
                try:
                    total += os.path.getsize(os.path.join(root, f))
                except OSError:
                    pass
        return total

    # ---- blur sigma check
    def section_sigma(self):
        d = self.work / "sigma"
        d.mkdir(exist_ok=True)
        edge = d / "edge.png"
        write_png_rgb(edge, 256, 8, lambda x, y: (255, 255, 255) if x >= 128 else (0, 0, 0))
        rows = []
        res = {}
        for op in ("blur-s2",) if self.quick else ("blur-s2", "blur-s8"):
            sigma = OPS[op]["sigma"]
            o = lambda tool: d / f"{op}-{tool}.ppm"
            cmds = {"ppfx": [str(self.ppfx), "apply", OPS[op]["chain"], "-i", edge, "-o", d / f"{op}-ppfx.png",
                             "-q", "--dither", "off"]}
            outs = {"ppfx": d / f"{op}-ppfx.png"}
            for tool, cmd in self.cmds.blur(sigma, OPS[op]["oiio"], edge, "png", o).items():
                if tool == "ffmpeg":
                    cmd = cmd[:-1] + ["-pix_fmt", "rgb24", cmd[-1]]
                cmds[tool] = cmd
                outs[tool] = o(tool)
            row = [OP_TITLES[op], f"{sigma:g}"]
            res[op] = {}
            for tool in ("ppfx", "vips", "magick", "oiiotool", "ffmpeg"):
                if tool not in cmds:
                    row.append("-")
                    continue
                _, rc, err = self.r.run(cmds[tool])
                if rc != 0:
                    self.r.failed("sigma check", tool, cmds[tool], rc, err)
                    row.append("failed")
                    continue
                s = edge_sigma(outs[tool])
                res[op][tool] = s
                row.append(f"{s:.2f}")
            rows.append(row)
        self.data["sigma"] = res
        self.add("## Blur: the sigma each command really applies")
        self.add()
        self.add("Measured on a black-to-white step edge (256x8, 8-bit): the spread of the blurred edge's derivative.")
        self.add()
        self.add(table(["operation", "asked sigma", "ppfx", "vips", "magick", "oiiotool", "ffmpeg"], rows))
        self.add()

    # ---- one image end to end
    def section_e2e(self):
        w, h = self.size
        ops = ["invert", "blur-s2", "bloom", "tonemap"] if self.quick else list(OPS)
        fmts = ["png", "jpg"] if self.quick else ["png", "jpg", "exr"]
        tools = ["ppfx", "vips", "magick", "oiiotool", "ffmpeg", "pfstools"]
        res = {}
        rows = []
        sizes_rows = []
        odir = self.out / "e2e"
        odir.mkdir(exist_ok=True)
        log(f"[e2e] {w}x{h}, {self.reps} rep(s)")
        for op in ops:
            for fmt in fmts:
                if self.quick and fmt != ("png" if op in ("invert", "tonemap") else "jpg"):
                    continue
                if op == "tonemap":
                    inp = self.inputs.hdr(w, h)
                else:
                    inp = self.inputs.photo(w, h, fmt)
                if inp is None:
                    log(f"  {op} {fmt}: no input (no tool to make it): skipped")
                    continue
                cmds = self.cmds.e2e(op, fmt, inp, odir, w, h)
                cases = [{"tool": t, "cmd": c, "out": o} for t, (c, o) in cmds.items()]
                r = self.r.measure(f"{op} {fmt}", cases, self.reps, warmup="ppfx")
                res[f"{op}/{fmt}"] = r
                best = fastest_peer(r, CONTEXT_ONLY.get(op, ()))
                ratio = (r["ppfx"]["median"] / r[best]["median"]) if best and "median" in r.get("ppfx", {}) else None
                label = OP_TITLES[op] + (" (HDR EXR in)" if op == "tonemap" else "")
                row = [label, fmt.upper()] + [cell(r.get(t)) + ("*" if t in CONTEXT_ONLY.get(op, ()) and t in r else "")
                                              for t in tools]
                row += [best or "-", fmt_ratio(ratio)]
                rows.append(row)
                if fmt == "png":
                    sizes_rows.append([label] + [f"{r[t]['size'] / 2 ** 20:.1f}" if t in r and r[t].get("size")
                                                 else "-" for t in tools])
                if ratio is not None:
                    self.goals.append(("e2e", f"{op} {fmt}", ratio))
        self.data["e2e"] = res
        self.add(f"## One {w}x{h} image, end to end (seconds, whole process: decode, process, encode)")
        self.add()
        self.add(table(["operation", "in/out", *tools, "fastest peer", "ratio"], rows))
        self.add()
        self.add("`*`: shown, not counted in the ratio (ffmpeg's tonemap=reinhard is L/(1+L) without the 2002 "
                 "operator's log-average key). `-`: the tool cannot do it with that format (vips and Debian's "
                 "ImageMagick 6 write no EXR; ffmpeg's negate and lutrgb have no float path), or is not installed.")
        self.add()
        if sizes_rows:
            self.add("PNG output sizes (MiB): each tool's default PNG encoder settings, which explain part of the "
                     "PNG times.")
            self.add()
            self.add(table(["operation", *tools], sizes_rows))
            self.add()

    # ---- compute only
    def ppfx_frame(self, chain, fmt, inp, w, h, frames=5, warm=2, extra=()):
        """ppfx accuracy's frame time: the chain rendered from a resident input texture, glFinish to glFinish,
        median of `frames` frames after `warm` untimed ones (ms); and the timer query's ms."""
        chain = Path(chain)
        csv_path = self.work / f"acc-{chain.stem}-{w}x{h}.csv"
        cmd = [str(self.ppfx), "accuracy", "--effects", str(chain.parent), "--effect", chain.stem, "--formats", fmt,
               "--inputs", str(inp), "--size", f"{w}x{h}", "--reps", str(frames), "--warmup", str(warm),
               "--csv", str(csv_path), "-q", *extra]
        t, rc, err = self.r.run(cmd)
        if rc != 0:
            self.r.failed(f"compute {chain.stem}", "ppfx", cmd, rc, err)
            return None
        with open(csv_path, newline="") as f:
            row = next(csv.DictReader(f))
        return {"wall_ms": float(row["wall_ms"]), "gpu_ms": float(row["gpu_ms"]), "process_s": t,
                "cmd": " ".join(cmd)}

    def section_compute(self):
        w, h = self.size
        ops = ["invert", "blur-s2"] if self.quick else list(OPS)
        png = self.inputs.photo(w, h, "png")
        raw = {k: self.inputs.photo(w, h, k) for k in ("v", "mpc", "tif", "rgb")}
        raw["pfs"] = self.inputs.hdr(w, h, "pfs") if not self.quick else None
        raw["gbrpf32"] = self.inputs.hdr(w, h, "gbrpf32") if not self.quick else None
        hdr = self.inputs.hdr(w, h)
        tools = ["vips", "magick", "oiiotool", "ffmpeg", "pfstools"]
        odir = self.out / "raw"
        odir.mkdir(exist_ok=True)
        rows = []
        res = {}
        log(f"[compute] {w}x{h}")
        for op in ops:
            inp = hdr if op == "tonemap" else png
            if inp is None:
                continue
            frame = self.ppfx_frame(OPS[op]["chain"], OPS[op]["fmt"], inp, w, h,
                                    frames=3 if self.quick else 5, warm=1 if self.quick else 2)
            peer = self.cmds.raw(op, raw, odir, w, h)
            cases = []
            for tool, (opc, copyc, out) in peer.items():
                cases.append({"tool": tool, "cmd": opc, "out": out})
                cases.append({"tool": tool + ":copy", "cmd": copyc, "out": out})
            r = self.r.measure(f"compute {op}", cases, self.reps, warmup=False) if cases else {}
            entry = {"ppfx": frame, "peers": r}
            # The operation's cost inside the peer's process: its time minus its plain copy's. Below the spread of
            # the repetitions (at least 5 ms) it cannot be told from zero: then that spread is the bound used, the
            # cell shows "<= bound" and the ratio ">=": ppfx is at least that many times slower.
            marg = {}
            bounded = {}
            for tool in peer:
                a, b = r.get(tool, {}), r.get(tool + ":copy", {})
                if "median" in a and "median" in b:
                    noise = max(max(a["times"]) - min(a["times"]), max(b["times"]) - min(b["times"]), 0.005)
                    m = a["median"] - b["median"]
                    marg[tool] = max(m, noise)
                    bounded[tool] = m < noise
            entry["marginal"] = marg
            entry["marginal_is_bound"] = bounded
            res[op] = entry
            counted = {t: v for t, v in marg.items() if t not in CONTEXT_ONLY.get(op, ())}
            whole = {t: r[t]["median"] for t in peer if "median" in r.get(t, {}) and t not in CONTEXT_ONLY.get(op, ())}
            best_m = min(counted, key=counted.get) if counted else None
            best_w = min(whole, key=whole.get) if whole else None
            f_ms = frame["wall_ms"] if frame else None
            ratio_m = f_ms / (counted[best_m] * 1000) if f_ms is not None and best_m else None
            ratio_w = f_ms / (whole[best_w] * 1000) if f_ms is not None and best_w else None
            row = [OP_TITLES[op], fmt_ms(f_ms), fmt_ms(frame["gpu_ms"]) if frame else "-"]
            for t in tools:
                if t in peer and "median" in r.get(t, {}):
                    m = marg.get(t)
                    ms = "-" if m is None else ("<= " if bounded.get(t) else "") + fmt_ms(m * 1000)
                    row.append(f"{fmt_s(r[t]['median'])} / {ms}" + ("*" if t in CONTEXT_ONLY.get(op, ()) else ""))
                else:
                    row.append("-")
            at_least = ">= " if best_m and bounded.get(best_m) else ""
            row += [best_m or "-", at_least + fmt_ratio(ratio_m), fmt_ratio(ratio_w)]
            rows.append(row)
            if ratio_m is not None:
                self.goals.append(("compute", op + (" (at least)" if at_least else ""), ratio_m))
        self.data["compute"] = res
        self.add(f"## Compute only, {w}x{h}")
        self.add()
        self.add("ppfx: `ppfx accuracy`'s frame time, the chain rendered from the input texture already on the GPU to "
                 "its last target, glFinish to glFinish (no file, no upload, no readback), median of 5 frames; the "
                 "timer query's figure beside it (llvmpipe's queries miss work it defers). Peers: the whole process "
                 "with its own uncompressed format in and out (vips .v, ImageMagick .mpc, uncompressed TIFF for "
                 "oiiotool, raw RGB for ffmpeg, a .pfs stream for pfstools), median seconds, then the marginal cost "
                 "of the operation in ms: that time minus the same tool's plain copy with the same I/O (`<= x`: below "
                 "the spread x of the repetitions, at least 5 ms, so no more than x). The ratio is ppfx's frame over "
                 "the fastest peer's marginal cost (compute against compute; `>=` where that cost is a bound); the "
                 "last column over the fastest peer's whole raw-I/O process.")
        self.add()
        self.add(table(["operation", "ppfx frame ms", "timer query ms", *[t + " s / ms" for t in tools],
                        "fastest (marginal)", "ratio", "ratio vs whole process"], rows))
        self.add()

    # ---- batch
    def ppfx_has_batch(self):
        p = subprocess.run([str(self.ppfx), "apply", "--help"], capture_output=True, text=True)
        return "--input-list" in p.stdout

    def section_batch(self):
        if self.quick:
            n, w, h, src = 6, 320, 180, self.size
        else:
            n, w, h, src = self.args.batch, 1920, 1080, (3840, 2160)
        made = self.inputs.batch(n, w, h, src)
        if made is None:
            log("[batch] no inputs: skipped")
            return
        d, w, h = made
        files = sorted(d.glob("*.jpg"))
        jobs = os.cpu_count() or 1
        q = lambda x: shlex.quote(str(x))
        chain = EFFECTS / "Sepia.pp"
        outd = lambda tool: self.out / ("batch-" + re.sub(r"[^A-Za-z0-9]+", "-", tool))
        cases = []
        has_batch = self.ppfx_has_batch()
        # One process per image: the whole batch in quick mode, the first `loop_n` images otherwise (the same cost
        # per image, a fraction of the run time); compared per image.
        loop_n = n if (self.quick or not has_batch) else min(n, self.args.batch_loop)
        loop_files = " ".join(q(f) for f in files[:loop_n])
        o = outd("ppfx per process")
        o.mkdir(exist_ok=True)
        cases.append({"tool": "ppfx, a process per image", "out": o, "images": loop_n,
                      "cmd": f"for f in {loop_files}; do {q(self.ppfx)} apply {q(chain)} -i \"$f\" "
                             f"-o {q(o)}/\"${{f##*/}}\" -q || exit 1; done"})
        if not has_batch:
            o = outd(f"ppfx -P{jobs}")
            o.mkdir(exist_ok=True)
            body = f'{q(self.ppfx)} apply {q(chain)} -i "$1" -o {q(o)}/"${{1##*/}}" -q'
            cases.append({"tool": f"ppfx, a process per image, xargs -P {jobs}", "out": o, "images": n,
                          "cmd": f"find {q(d)} -name '*.jpg' -print0 | xargs -0 -n 1 -P {jobs} sh -c {q(body)} sh"})
        else:
            lst = self.work / f"batch-{n}.txt"
            lst.write_text("".join(f"{f}\n" for f in files))
            o = outd("ppfx batch")
            o.mkdir(exist_ok=True)
            cases.append({"tool": "ppfx, one batch process", "out": o, "images": n,
                          "cmd": [str(self.ppfx), "apply", chain, "--input-list", lst, "-o", o, "-q"]})
            if jobs > 1:
                o = outd(f"ppfx shard {jobs}")
                o.mkdir(exist_ok=True)
                one = f"{q(self.ppfx)} apply {q(chain)} --input-list {q(lst)} -o {q(o)} -q --shard"
                cases.append({"tool": f"ppfx, {jobs} batch processes (--shard k/{jobs})", "out": o, "images": n,
                              "cmd": f"pids=; for k in $(seq 0 {jobs - 1}); do {one} $k/{jobs} & pids=\"$pids $!\"; "
                                     f"done; rc=0; for p in $pids; do wait $p || rc=1; done; exit $rc"})
        if self.peers.vips:
            o = outd("vips")
            o.mkdir(exist_ok=True)
            body = f'{q(self.peers.vips)} recomb "$1" {q(o)}/"${{1##*/}}[Q=95]" {q(self.cmds.sepia_mat)}'
            cases.append({"tool": f"vips, a process per image, xargs -P {jobs}", "out": o, "images": n,
                          "cmd": f"find {q(d)} -name '*.jpg' -print0 | xargs -0 -n 1 -P {jobs} sh -c {q(body)} sh"})
        if self.peers.mogrify:
            o = outd("mogrify")
            o.mkdir(exist_ok=True)
            cases.append({"tool": "magick mogrify, one process", "out": o, "images": n,
                          "cmd": self.peers.mogrify + ["-path", o, "-quality", "95", "-sepia-tone", "80%", *files]})
        if self.peers.ffmpeg:
            o = outd("ffmpeg")
            o.mkdir(exist_ok=True)
            cases.append({"tool": "ffmpeg, one process (image sequence)", "out": o, "images": n,
                          "cmd": [self.peers.ffmpeg, "-v", "error", "-y", "-i", d / "%03d.jpg", "-vf", FF_SEPIA,
                                  "-q:v", "2", o / "%03d.jpg"]})
        reps = 1 if self.quick else self.args.batch_reps
        log(f"[batch] {n} x {w}x{h} JPEG, sepia, {reps} rep(s)")
        r = self.r.measure("batch", cases, reps, warmup=False)
        images = {c["tool"]: c["images"] for c in cases}
        for t, v in r.items():
            v["images"] = images[t]
            if "median" in v:
                v["per_image_s"] = v["median"] / images[t]
        self.data["batch"] = {"n": n, "w": w, "h": h, "results": r, "ppfx_batch_mode": has_batch}
        rows = []
        for t, v in r.items():
            if "median" in v:
                rows.append([t, v["images"], cell(v), f"{1 / v['per_image_s']:.1f}", f"{v['per_image_s'] * 1000:.0f}"])
            else:
                rows.append([t, v["images"], "failed", "-", "-"])
        ppfx_best = min((v["per_image_s"] for t, v in r.items() if t.startswith("ppfx") and "per_image_s" in v),
                        default=None)
        peers = {t: v["per_image_s"] for t, v in r.items() if not t.startswith("ppfx") and "per_image_s" in v}
        best = min(peers, key=peers.get) if peers else None
        ratio = (peers[best] / ppfx_best) if best and ppfx_best else None
        if ratio is not None:
            self.goals.append(("batch", "throughput", ratio))
        self.add(f"## Batch: {n} JPEGs of {w}x{h}, sepia, JPEG quality 95 out")
        self.add()
        if has_batch:
            text = (f"ppfx as one batch process (`--input-list`), as {jobs} such processes splitting the list "
                    f"(`--shard`), and, for comparison, one process per image over the first {loop_n} images")
        else:
            text = (f"This ppfx takes one input per process: the batch is a shell loop of {n} processes, and the "
                    f"same through `xargs -P {jobs}`")
        if self.peers.vips:
            text += f"; vips one process per image through `xargs -P {jobs}`"
        if self.peers.mogrify or self.peers.ffmpeg:
            text += "; " + " and ".join(x for x, ok in (("`mogrify`", self.peers.mogrify),
                                                        ("ffmpeg (an image sequence)", self.peers.ffmpeg)) if ok)
            text += " the whole batch in one process"
        self.add(text + f". {reps} run(s) of each.")
        self.add()
        self.add(table(["tool", "images", "seconds, median (min)", "images/s", "ms per image"], rows))
        self.add()
        if best:
            self.add(f"Throughput ratio ppfx (best) / fastest peer ({best}): **{fmt_ratio(ratio)}**.")
        else:
            self.add("No peer ran: no throughput ratio.")
        self.add()

    # ---- size sweep
    def section_size(self):
        sizes = [(672, 378), (1344, 756), (2688, 1512), (3840, 2160), (5376, 3024)]
        if self.quick:
            return
        rows = []
        res = {}
        odir = self.out / "size"
        odir.mkdir(exist_ok=True)
        log("[size] invert, JPEG in and out")
        series = {}
        for (w, h) in sizes:
            inp = self.inputs.photo(w, h, "jpg")
            if inp is None:
                continue
            cmds = self.cmds.e2e("invert", "jpg", inp, odir, w, h)
            cases = [{"tool": t, "cmd": c, "out": o} for t, (c, o) in cmds.items() if t != "oiiotool"]
            r = self.r.measure(f"size {w}x{h}", cases, self.reps, warmup="ppfx")
            frame = self.ppfx_frame(OPS["invert"]["chain"], "R8G8B8", self.inputs.photo(w, h, "png"), w, h)
            res[f"{w}x{h}"] = {"e2e": r, "ppfx_frame": frame}
            mp = human_mp(w, h)
            row = [f"{w}x{h}", f"{mp:.2f}"]
            for t in ("ppfx", "vips", "magick", "ffmpeg"):
                row.append(cell(r.get(t)))
                if "median" in r.get(t, {}):
                    series.setdefault(t, []).append((mp, r[t]["median"]))
            row.append(fmt_ms(frame["wall_ms"]) if frame else "-")
            row.append(f"{frame['wall_ms'] / mp:.1f}" if frame else "-")
            if frame:
                series.setdefault("ppfx frame", []).append((mp, frame["wall_ms"] / 1000))
            rows.append(row)
        fits = []
        for t, pts in series.items():
            a, b, worst = linear_fit([p[0] for p in pts], [p[1] for p in pts])
            lo = (pts[1][1] - pts[0][1]) / (pts[1][0] - pts[0][0]) if len(pts) > 1 else float("nan")
            hi = (pts[-1][1] - pts[-2][1]) / (pts[-1][0] - pts[-2][0]) if len(pts) > 1 else float("nan")
            fits.append([t, f"{a * 1000:.0f}", f"{b * 1000:.1f}", f"{lo * 1000:.1f}", f"{hi * 1000:.1f}",
                         f"{worst * 100:.1f} %"])
            res.setdefault("fits", {})[t] = {"fixed_s": a, "s_per_mp": b, "worst_rel_residual": worst,
                                             "slope_smallest_s_per_mp": lo, "slope_largest_s_per_mp": hi}
        self.data["size"] = res
        if "ppfx frame" in res.get("fits", {}):
            self.goals.append(("linear", "ppfx frame", res["fits"]["ppfx frame"]["worst_rel_residual"]))
        if "ppfx" in res.get("fits", {}):
            self.goals.append(("linear", "ppfx end to end", res["fits"]["ppfx"]["worst_rel_residual"]))
        self.add("## Cost against image size: invert, JPEG in and out")
        self.add()
        self.add(table(["size", "MP", "ppfx", "vips", "magick", "ffmpeg", "ppfx frame ms", "ppfx frame ms/MP"], rows))
        self.add()
        self.add("Least-squares line t = fixed + slope x MP per tool; the cost per added MP between the two smallest "
                 "and between the two largest sizes; and the largest distance of a point from the line, as a share "
                 "of the largest time (the goal: at most 5 %):")
        self.add()
        self.add(table(["series", "fixed ms", "ms per MP (fit)", "ms per MP, 0.25 -> 1 MP", "ms per MP, 8.3 -> 16 MP",
                        "largest residual"], fits))
        self.add()

    # ---- chain length
    def section_chain(self):
        counts = [1, 16] if self.quick else [1, 2, 4, 8, 16]
        w, h = self.size
        cw, ch = (w, h) if self.quick else (1920, 1080)
        inp = self.inputs.photo(w, h, "jpg")
        cinp = self.inputs.photo(cw, ch, "png")
        if inp is None:
            return
        odir = self.out / "chain"
        odir.mkdir(exist_ok=True)
        log(f"[chain] sepia x N, {w}x{h} JPEG end to end; frames at {cw}x{ch}")
        rows = []
        res = {}
        for n in counts:
            chain = CHAINS / f"SepiaX{n:02d}.pp"
            cases = [{"tool": "ppfx", "cmd": self.cmds.ppfx(chain, inp, odir / f"x{n}-ppfx.jpg"),
                      "out": odir / f"x{n}-ppfx.jpg"},
                     {"tool": "ppfx-nofuse", "cmd": self.cmds.ppfx(chain, inp, odir / f"x{n}-nofuse.jpg") + ["--no-fuse"],
                      "out": odir / f"x{n}-nofuse.jpg"}]
            if self.peers.magick:
                o = odir / f"x{n}-magick.jpg"
                cases.append({"tool": "magick", "out": o,
                              "cmd": self.peers.magick + [inp] + ["-sepia-tone", "80%"] * n + ["-quality", "95", o]})
            if self.peers.ffmpeg:
                o = odir / f"x{n}-ffmpeg.jpg"
                cases.append({"tool": "ffmpeg", "out": o,
                              "cmd": [self.peers.ffmpeg, "-v", "error", "-y", "-i", inp, "-vf",
                                      ",".join([FF_SEPIA] * n), "-q:v", "2", "-frames:v", "1", o]})
            r = self.r.measure(f"chain x{n}", cases, self.reps, warmup="ppfx")
            frame = self.ppfx_frame(chain, "R8G8B8", cinp, cw, ch, frames=3 if self.quick else 5,
                                    warm=1 if self.quick else 2) if cinp else None
            nofuse = self.ppfx_frame(chain, "R8G8B8", cinp, cw, ch, frames=3 if self.quick else 5,
                                     warm=1 if self.quick else 2, extra=["--no-fuse"]) if cinp else None
            res[n] = {"e2e": r, "ppfx_frame": frame, "ppfx_frame_nofuse": nofuse}
        base = res[counts[0]]
        for n in counts:
            r = res[n]["e2e"]
            row = [str(n)]
            for t in ("ppfx", "ppfx-nofuse", "magick", "ffmpeg"):
                if "median" in r.get(t, {}) and "median" in base["e2e"].get(t, {}):
                    row.append(f"{cell(r[t])}, x{r[t]['median'] / base['e2e'][t]['median']:.2f}")
                else:
                    row.append("-")
            for key in ("ppfx_frame", "ppfx_frame_nofuse"):
                f, f1 = res[n][key], base[key]
                row.append(f"{fmt_ms(f['wall_ms'])}, x{f['wall_ms'] / f1['wall_ms']:.2f}" if f and f1 else "-")
            rows.append(row)
        last = counts[-1]
        if res[last]["ppfx_frame"] and base["ppfx_frame"]:
            self.goals.append(("chain", f"frame x{last}",
                               res[last]["ppfx_frame"]["wall_ms"] / base["ppfx_frame"]["wall_ms"]))
        if "median" in res[last]["e2e"].get("ppfx", {}) and "median" in base["e2e"].get("ppfx", {}):
            self.goals.append(("chain", f"end to end x{last}",
                               res[last]["e2e"]["ppfx"]["median"] / base["e2e"]["ppfx"]["median"]))
        self.data["chain"] = {str(k): v for k, v in res.items()}
        self.add(f"## Cost against chain length: N sepia passes (bench/chains/SepiaXNN.pp)")
        self.add()
        self.add(f"End to end on the {w}x{h} JPEG (seconds, and the factor over one pass); ImageMagick runs "
                 f"`-sepia-tone` N times in one process, ffmpeg N colorchannelmixer filters in one graph; "
                 f"`ppfx --no-fuse` runs every pass in its own program, as before fusion. The frame columns are "
                 f"ppfx's frame time at {cw}x{ch} (ms), fused and not.")
        self.add()
        self.add(table(["passes", "ppfx", "ppfx --no-fuse", "magick", "ffmpeg", "ppfx frame ms",
                        "ppfx --no-fuse frame ms"], rows))
        self.add()

    # ---- where ppfx's time goes
    def strace_phases(self, chain, inp, out, reps):
        """Phase boundaries of one `ppfx apply`, from the times of its file opens (strace): start-up until the
        chain is opened, the input's decode until Mesa's driver is opened, context creation until the first
        shader file, then shader compilation + upload + frame + readback until the temporary output file is
        created, the encode until it is renamed, and the exit."""
        st = self.work / "strace.txt"
        names = ["start-up", "parse", "decode", "context", "compile+upload+frame+readback", "encode", "exit"]
        runs = []
        for _ in range(reps):
            cmd = [self.peers.strace, "-f", "-ttt", "--seccomp-bpf", "-e",
                   "trace=execve,openat,rename,renameat,renameat2,exit_group", "-o", str(st),
                   str(self.ppfx), "apply", str(chain), "-i", str(inp), "-o", str(out), "-q"]
            if Path(out).exists():
                Path(out).unlink()
            _, rc, err = self.r.run(cmd)
            if rc != 0:
                if "seccomp" in err:
                    cmd.remove("--seccomp-bpf")
                    _, rc, err = self.r.run(cmd)
                if rc != 0:
                    self.r.failed("breakdown strace", "ppfx", cmd, rc, err)
                    return None
            t = {}
            for line in st.read_text(errors="replace").splitlines():
                m = re.match(r"^\d+\s+(\d+\.\d+)\s+(\w+)\((.*)$", line)
                if not m:
                    continue
                ts, call, rest = float(m.group(1)), m.group(2), m.group(3)
                if call == "execve" and "exec" not in t:
                    t["exec"] = ts
                elif call == "openat":
                    if "chain" not in t and Path(chain).name in rest:
                        t["chain"] = ts
                    elif "input" not in t and str(Path(inp).name) in rest and "chain" in t:
                        t["input"] = ts
                    elif "dri" not in t and "_dri.so" in rest and "ENOENT" not in rest:
                        t["dri"] = ts
                    elif "shader" not in t and "dri" in t and re.search(r'/shaders/[^"]+\.(frag|vert|glsl)"', rest):
                        t["shader"] = ts
                    elif "tmp" not in t and ".ppfx-tmp" in rest:
                        t["tmp"] = ts
                elif call.startswith("rename") and ".ppfx-tmp" in rest and "renamed" not in t:
                    t["renamed"] = ts
                elif call == "exit_group":
                    t["exit"] = ts
            keys = ["exec", "chain", "input", "dri", "shader", "tmp", "renamed", "exit"]
            if not all(k in t for k in keys) or any(t[a] > t[b] for a, b in zip(keys, keys[1:])):
                log("  breakdown: the file opens came in an unexpected order; phases left out")
                return None
            runs.append([t[b] - t[a] for a, b in zip(keys, keys[1:])])
        return {n: median([r[i] for r in runs]) for i, n in enumerate(names)}

    def section_breakdown(self):
        d = self.work / "breakdown"
        d.mkdir(exist_ok=True)
        tiny = d / "tiny.png"
        write_png_rgb(tiny, 16, 16, lambda x, y: (x * 16, y * 16, 128))
        tiny_exr = d / "tiny.exr"
        self.inputs.identity(tiny, tiny_exr)
        reps = 1 if self.quick else 5
        log("[breakdown] start-up and compile")
        cases = [{"tool": "ppfx --help", "cmd": [str(self.ppfx), "--help"]},
                 {"tool": "ppfx check Inverse.pp", "cmd": [str(self.ppfx), "check", str(EFFECTS / "Inverse.pp")]}]
        if self.peers.oiiotool:
            cases.append({"tool": "oiiotool --help", "cmd": [self.peers.oiiotool, "--help"]})
        if self.peers.vips:
            cases.append({"tool": "vips --version", "cmd": [self.peers.vips, "--version"]})
        r0 = self.r.measure("start-up", cases, reps, warmup=True)
        cases = []
        tiny_chains = [("Inverse", EFFECTS / "Inverse.pp", tiny), ("Bloom", EFFECTS / "Bloom.pp", tiny),
                       ("ReinhardGlobal", CHAINS / "ReinhardGlobal.pp", tiny_exr)]
        if self.quick:
            tiny_chains = tiny_chains[1:2]
        for name, chain, inp in tiny_chains:
            out = d / f"tiny-{name}.png"
            cases.append({"tool": f"{name} warm", "cmd": self.cmds.ppfx(chain, inp, out), "out": out})
            cases.append({"tool": f"{name} cold", "cmd": self.cmds.ppfx(chain, inp, out), "out": out,
                          "env": {"MESA_SHADER_CACHE_DISABLE": "true"}})
        r1 = self.r.measure("16x16 apply", cases, reps, warmup=True)
        libs = None
        if shutil.which("ldd"):
            p = subprocess.run(["ldd", str(self.ppfx)], capture_output=True, text=True)
            libs = len([l for l in p.stdout.splitlines() if "=>" in l])
        self.data["breakdown"] = {"startup": r0, "tiny": r1, "shared_libraries": libs}
        self.add("## Where ppfx's time goes")
        self.add()
        self.add(f"Start-up (whole processes, {reps} runs; ppfx links {libs} shared libraries):")
        self.add()
        self.add(table(["command", "seconds, median (min)"], [[t, cell(v)] for t, v in r0.items()]))
        self.add()
        self.add("A 16x16 image through a chain, with Mesa's shader cache (warm: the chain ran just before) and "
                 "without it (`MESA_SHADER_CACHE_DISABLE=true`: every shader compiled by llvmpipe):")
        self.add()
        rows = []
        for name, _, _ in tiny_chains:
            wv, cv = r1.get(f"{name} warm"), r1.get(f"{name} cold")
            diff = (cv["median"] - wv["median"]) if wv and cv and "median" in wv and "median" in cv else None
            rows.append([name, cell(wv), cell(cv), fmt_ms(diff * 1000) if diff is not None else "-"])
        self.add(table(["chain", "warm cache", "cold (no cache)", "compile cost ms"], rows))
        self.add()
        if self.quick or not self.peers.strace:
            if not self.peers.strace:
                self.add("(strace is not installed: the phase timeline is left out.)")
                self.add()
            return
        w, h = self.size
        log("[breakdown] phases (strace)")
        phases = {}
        runs = [("Inverse", EFFECTS / "Inverse.pp", "png", self.inputs.photo(w, h, "png"), "png"),
                ("Inverse", EFFECTS / "Inverse.pp", "jpg", self.inputs.photo(w, h, "jpg"), "jpg"),
                ("Inverse", EFFECTS / "Inverse.pp", "exr", self.inputs.photo(w, h, "exr"), "exr"),
                ("Inverse", EFFECTS / "Inverse.pp", "tif raw -> jpg", self.inputs.photo(w, h, "tif"), "jpg"),
                ("Inverse", EFFECTS / "Inverse.pp", "tif raw -> png level 0", self.inputs.photo(w, h, "tif"), "png0"),
                ("ReinhardGlobal", CHAINS / "ReinhardGlobal.pp", "HDR exr -> 8-bit png", self.inputs.hdr(w, h), "png8"),
                ("Inverse", EFFECTS / "Inverse.pp", "16x16 png", tiny, "png")]
        rows = []
        for name, chain, label, inp, ofmt in runs:
            if inp is None:
                continue
            out = d / f"phase-{name}.{'png' if ofmt in ('png0', 'png8') else ofmt}"
            if ofmt in ("png0", "png8"):
                extra = ["--png-compression", "0"] if ofmt == "png0" else ["--depth", "8"]
                ph = self.strace_phases_extra(chain, inp, out, 3, extra)
            else:
                ph = self.strace_phases(chain, inp, out, 3)
            if ph is None:
                continue
            phases[f"{name} {label}"] = ph
            rows.append([f"{name} {label}"] + [f"{v * 1000:.0f}" for v in ph.values()] +
                        [f"{sum(ph.values()):.2f}"])
        self.data["breakdown"]["phases"] = phases
        if rows:
            self.add(f"Phases of one `ppfx apply` at {w}x{h} (ms, median of 3, under strace: the times at which the "
                     "chain, the input, Mesa's driver, the first shader file and the temporary output are opened "
                     "and the output renamed):")
            self.add()
            self.add(table(["run", "start-up", "parse", "decode", "context", "compile+upload+frame+readback",
                            "encode", "exit", "total s"], rows))
            self.add()
        self.breakdown_memory(d, w, h)
        if self.peers.vips:
            v = self.peers.vips
            cases = [{"tool": "v -> v", "cmd": [v, "copy", self.inputs.photo(w, h, "v"), d / "c.v"], "out": d / "c.v"},
                     {"tool": "v -> png", "cmd": [v, "copy", self.inputs.photo(w, h, "v"), d / "c.png"],
                      "out": d / "c.png"},
                     {"tool": "v -> jpg", "cmd": [v, "copy", self.inputs.photo(w, h, "v"), f"{d / 'c.jpg'}[Q=95]"],
                      "out": d / "c.jpg"},
                     {"tool": "png -> v", "cmd": [v, "copy", self.inputs.photo(w, h, "png"), d / "c2.v"],
                      "out": d / "c2.v"},
                     {"tool": "jpg -> v", "cmd": [v, "copy", self.inputs.photo(w, h, "jpg"), d / "c3.v"],
                      "out": d / "c3.v"}]
            r = self.r.measure("vips codecs", cases, 3, warmup=True)
            self.data["breakdown"]["vips_codecs"] = r
            base = r.get("v -> v", {}).get("median")
            rows = [[t, cell(x), fmt_ms((x["median"] - base) * 1000) if base and "median" in x else "-"]
                    for t, x in r.items()]
            self.add(f"vips's codecs at {w}x{h} for comparison (whole process; the last column is over the raw "
                     "copy, i.e. the decode or encode alone):")
            self.add()
            self.add(table(["vips copy", "seconds, median (min)", "ms over v -> v"], rows))
            self.add()

    def breakdown_memory(self, d, w, h):
        """The driver's transfers and the cost of fresh memory (bench/probes/gl_transfer.cpp), and ppfx with glibc
        asked to back its large allocations with transparent huge pages."""
        probe_src = REPO / "bench" / "probes" / "gl_transfer.cpp"
        gxx = shutil.which("g++") or shutil.which("c++")
        probe = d / "gl_transfer"
        rows = []
        if gxx:
            p = subprocess.run([gxx, "-O2", "-std=c++17", str(probe_src), "-lEGL", "-lOpenGL", "-o", str(probe)],
                               capture_output=True, text=True)
            if p.returncode == 0:
                p = subprocess.run([str(probe), str(w), str(h)], capture_output=True, text=True)
                for line in p.stdout.splitlines():
                    parts = line.split()
                    if len(parts) == 3:
                        rows.append([parts[0], parts[1], parts[2]])
                if p.returncode != 0:
                    log("  gl_transfer probe: " + p.stderr.strip()[-300:])
            else:
                log("  gl_transfer probe did not build: " + p.stderr.strip()[-300:])
        self.data["breakdown"]["gl_transfer"] = rows
        if rows:
            self.add(f"The driver's transfers and fresh memory at {w}x{h}, without ppfx (bench/probes/gl_transfer.cpp, "
                     "ms, median and min of 7; 8-bit RGBA is 33 MB): ppfx uploads 8-bit RGB into RGBA8 textures and "
                     "reads RGB back from RGBA targets; every image-sized buffer it allocates is fresh memory.")
            self.add()
            self.add(table(["case", "median ms", "min ms"], rows))
            self.add()
        thp = Path("/sys/kernel/mm/transparent_hugepage/enabled")
        mode = re.search(r"\[(\w+)\]", thp.read_text()).group(1) if thp.exists() else None
        cases = []
        for fmt in ("jpg", "png"):
            inp = self.inputs.photo(w, h, fmt)
            if inp is None:
                continue
            out = d / f"thp.{fmt}"
            cmd = self.cmds.ppfx(EFFECTS / "Inverse.pp", inp, out)
            cases.append({"tool": f"{fmt} default", "cmd": cmd, "out": out})
            cases.append({"tool": f"{fmt} huge pages", "cmd": cmd, "out": out,
                          "env": {"GLIBC_TUNABLES": "glibc.malloc.hugetlb=1"}})
        r = self.r.measure("huge pages", cases, 3, warmup=True)
        self.data["breakdown"]["hugepages"] = {"thp_mode": mode, "results": r}
        rows = []
        for fmt in ("jpg", "png"):
            a, b = r.get(f"{fmt} default", {}), r.get(f"{fmt} huge pages", {})
            if "median" in a and "median" in b:
                rows.append([f"Inverse, {fmt.upper()} in and out", cell(a), cell(b),
                             fmt_ms((a["median"] - b["median"]) * 1000)])
        if rows:
            self.add(f"The same `ppfx apply` with glibc's large allocations on transparent huge pages "
                     f"(`GLIBC_TUNABLES=glibc.malloc.hugetlb=1`; the kernel's THP mode here: {mode}), 3 runs:")
            self.add()
            self.add(table(["run", "as built", "huge pages", "saved ms"], rows))
            self.add()

    def strace_phases_extra(self, chain, inp, out, reps, extra):
        saved = self.ppfx
        # the same timeline with extra apply options: run through a wrapper script
        wrapper = self.work / "ppfx-extra.sh"
        wrapper.write_text("#!/bin/sh\nexec " + shlex.quote(str(saved)) + ' "$@" ' +
                           " ".join(shlex.quote(e) for e in extra) + "\n")
        wrapper.chmod(0o755)
        self.ppfx = wrapper
        try:
            return self.strace_phases(chain, inp, out, reps)
        finally:
            self.ppfx = saved

    # ---- the goals of issue 7
    def section_goals(self):
        def worst(kind):
            xs = [(label, v) for k, label, v in self.goals if k == kind]
            return max(xs, key=lambda x: x[1]) if xs else None

        rows = []
        e = [(l, v) for k, l, v in self.goals if k == "e2e"]
        if e:
            met = sum(1 for _, v in e if v <= 1.0)
            wl, wv = max(e, key=lambda x: x[1])
            bl, bv = min(e, key=lambda x: x[1])
            rows.append(["end to end, one image, every operation", "<= 1.0",
                         f"{met} of {len(e)} met; best {bl} {bv:.2f}, worst {wl} {wv:.2f}",
                         "yes" if met == len(e) else "no"])
        c = [(l, v) for k, l, v in self.goals if k == "compute"]
        if c:
            # "(at least)": the peer's cost is below the noise; a bound of 1 or less decides nothing.
            met = sum(1 for l, v in c if v <= 1.0 and "(at least)" not in l)
            open_ = sum(1 for l, v in c if v <= 1.0 and "(at least)" in l)
            wl, wv = max(c, key=lambda x: x[1])
            bl, bv = min(c, key=lambda x: x[1])
            rows.append(["compute only", "<= 1.0", f"{met} of {len(c)} met" + (f", {open_} undecided" if open_ else "")
                         + f"; best {bl} {bv:.2f}, worst {wl} {wv:.2f}", "yes" if met == len(c) else "no"])
        for k, l, v in self.goals:
            if k == "batch":
                rows.append(["batch throughput, ppfx over fastest peer", ">= 2", f"{v:.2f}", "yes" if v >= 2 else "no"])
        for k, l, v in self.goals:
            if k == "chain":
                rows.append([f"chain length, {l} over one pass", "<= 1.2", f"{v:.2f}", "yes" if v <= 1.2 else "no"])
        for k, l, v in self.goals:
            if k == "linear":
                rows.append([f"cost linear in pixels ({l}): largest residual from a line, share of the largest time",
                             "<= 5 %", f"{v * 100:.1f} %", "yes" if v <= 0.05 else "no"])
        self.data["goals"] = [{"kind": k, "label": l, "value": v} for k, l, v in self.goals]
        self.add("## The goals of issue 7 (medians)")
        self.add()
        self.add(table(["goal", "target", "measured", "met"], rows))
        self.add()

    def run(self):
        start = time.time()
        sections = self.args.sections.split(",") if self.args.sections else [
            "machine", "sigma", "e2e", "compute", "batch", "size", "chain", "breakdown"]
        if "machine" not in sections:
            sections.insert(0, "machine")
        for s in sections:
            getattr(self, "section_" + s)()
        if "machine" in sections:
            pass
        self.section_goals()
        elapsed = time.time() - start
        self.data["elapsed_s"] = elapsed
        self.data["load_end"] = os.getloadavg()
        self.add(f"Run time {elapsed / 60:.1f} min; load average at the end: "
                 f"{', '.join(f'{x:.2f}' for x in self.data['load_end'])}.")
        if self.r.peer_failures:
            self.add()
            self.add("Peer commands that failed and were left out:")
            self.add()
            for f in self.r.peer_failures:
                self.add("    " + f.replace("\n", "\n    "))
        report = "\n".join(self.md) + "\n"
        print(report)
        if self.args.markdown:
            Path(self.args.markdown).write_text(report)
        if self.args.json:
            Path(self.args.json).write_text(json.dumps(self.data, indent=1, default=str))
        if self.r.ppfx_errors:
            log(f"{len(self.r.ppfx_errors)} ppfx command(s) failed:")
            for e in self.r.ppfx_errors:
                log("  " + e)
            return 1
        return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small images, one repetition, no size sweep (< 1 min)")
    ap.add_argument("--ppfx", default=str(REPO / "build" / "pp" / "ppfx"), help="the ppfx binary")
    ap.add_argument("--work", default=None, help="folder for inputs and outputs (default: build/bench or "
                                                  "build/bench-quick beside the binary's build folder)")
    ap.add_argument("--reps", type=int, default=0, help="timed runs per command (default 3; quick 1)")
    ap.add_argument("--batch", type=int, default=200, help="images in the batch (full mode)")
    ap.add_argument("--batch-reps", type=int, default=1, help="runs of the whole batch (full mode)")
    ap.add_argument("--batch-loop", type=int, default=50,
                    help="images run as one process each, for comparison, when ppfx has a batch mode (full mode)")
    ap.add_argument("--sections", default=None,
                    help="comma-separated: sigma,e2e,compute,batch,size,chain,breakdown (default all)")
    ap.add_argument("--no-peers", action="store_true", help="ppfx only")
    ap.add_argument("--peers", help="comma-separated subset of " + ",".join(PEER_NAMES) + " (default all installed)")
    ap.add_argument("--ppfx-label", help="what the ppfx binary is, for the report (default: this checkout's commit)")
    ap.add_argument("--markdown", help="write the report here too")
    ap.add_argument("--json", help="write every measurement here")
    args = ap.parse_args()
    if not Path(args.ppfx).exists():
        print(f"bench: no ppfx binary at {args.ppfx} (build it, or pass --ppfx)", file=sys.stderr)
        return 1
    if args.work is None:
        build = Path(args.ppfx).resolve().parent.parent
        args.work = str(build / ("bench-quick" if args.quick else "bench"))
    return Bench(args).run()


if __name__ == "__main__":
    sys.exit(main())
