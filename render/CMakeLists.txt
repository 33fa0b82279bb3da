# finwing_render: headless OSMesa rendering of finwing models (MuJoCo's scene
# and context in an off-screen buffer), force overlays, montages, strobe
# images, PNG frames and H.264 MP4 video; `finwing render`'s request as one
# call (request.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET
  libavcodec libavformat libavutil libswscale)
find_path(LODEPNG_INCLUDE_DIR lodepng.h REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)

add_library(finwing_render STATIC
  gl_context.cc
  image.cc
  png.cc
  camera.cc
  renderer.cc
  overlay.cc
  recorder.cc
  draw.cc
  compose.cc
  video.cc
  video_read.cc
  parts.cc
  session.cc
  jobs.cc
  video_job.cc
  request.cc
  bench.cc
)
target_include_directories(finwing_render PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${LODEPNG_INCLUDE_DIR})
target_link_libraries(finwing_render
  PUBLIC finwing finwing_assets
  PRIVATE finwing_flags PkgConfig::OSMESA PkgConfig::LIBAV ${LODEPNG_LIBRARY})

if(FINWING_BUILD_TESTS)
  finwing_gtest(render_request_test LABEL model LINK finwing_render)
endif()
