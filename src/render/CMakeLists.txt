# etank_render: MuJoCo scenes drawn offscreen (EGL on Mesa), the frame overlay, and videos encoded by ffmpeg.
find_package(fmt REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
add_library(etank_render
  gl_context.cpp
  frame_overlay.cpp
  scene_renderer.cpp
  video_encoder.cpp)
target_link_libraries(etank_render PUBLIC etank_sim etank_io mujoco::mujoco fmt::fmt PRIVATE OpenGL::EGL etank_warnings)
etank_library(etank_render COMPONENT sim)
