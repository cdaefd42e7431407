# The renderer and the encoder on the real models (offscreen EGL on Mesa; ffmpeg/ffprobe from scripts/setup).
etank_add_test(render_test
  SOURCES render_test.cpp video_encoder_test.cpp
  LIBS etank_render etank_stack)
etank_add_test(video_cli_test
  SOURCES video_cli_test.cpp
  LIBS etank_io etank_render)
add_dependencies(video_cli_test etank)
etank_add_test(paired_video_cli_test
  SOURCES paired_video_cli_test.cpp
  LIBS etank_io etank_render)
add_dependencies(paired_video_cli_test etank)
