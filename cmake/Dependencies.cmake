# Every dependency comes from Debian's packages (cmake/setup-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED) # only for the module libppfx_oiio.so and the tests' witness reads
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(TIFF REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# Debian's OpenImageIO config names /usr/include/opencv4 as an include directory although ppfx never uses OpenCV;
# drop it so the build does not depend on the OpenCV headers being installed.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_inc)
  list(FILTER _oiio_inc EXCLUDE REGEX "opencv")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
endif()
