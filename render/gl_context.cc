#include "render/gl_context.h"

#include <GL/osmesa.h>

#include "render/error.h"

namespace finwing::render {

GlContext::GlContext() {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw RenderError("OSMesa: could not create an off-screen context");
  context_ = ctx;
  MakeCurrent();
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixel_,
                         GL_UNSIGNED_BYTE, 1, 1)) {
    throw RenderError("OSMesa: could not make the off-screen context current");
  }
}

}  // namespace finwing::render
