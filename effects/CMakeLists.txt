# Special pass classes (controllers named by Pass/@Class). Each registers itself through a registration
# function called from registerBuiltinClasses(); adding one means adding a file here, not editing the engine.
file(GLOB PPFX_EFFECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/classes/*.cpp)
add_library(ppfx_effects STATIC ${PPFX_EFFECT_SOURCES})
target_include_directories(ppfx_effects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppfx_effects PUBLIC ppfx_core)

# AsciiGlyphs rasterizes its glyph ramp from a system font (Debian: libfreetype-dev, fonts-dejavu-core).
find_package(Freetype REQUIRED)
target_link_libraries(ppfx_effects PRIVATE Freetype::Freetype)
