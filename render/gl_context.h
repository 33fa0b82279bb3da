// A headless OpenGL context from OSMesa (software rendering, no GPU, no
// display). MuJoCo's renderer finds OSMesaGetProcAddress in the process and
// loads its GL functions from it, so this context must be current before
// mjr_makeContext and while rendering. (It looks for eglGetProcAddress
// first: the program must not link libEGL as well.)
#pragma once

namespace finwing::render {

class GlContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and
  // makes it current on this thread. Throws RenderError.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread again.
  void MakeCurrent();

 private:
  void* context_ = nullptr;
  // OSMesa needs a colour buffer of its own even though MuJoCo draws into
  // its off-screen framebuffer object; one pixel is enough.
  unsigned char pixel_[4] = {0, 0, 0, 0};
};

}  // namespace finwing::render
