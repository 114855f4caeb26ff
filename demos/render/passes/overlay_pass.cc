// The 2D overlay (lines, points, text in pixels) over everything, blended,
// into the items' target.
#include "render_pass.h"

namespace reach::render_detail {

void OverlayPass(RendererCore& m, Frame& frame) {
  if (frame.any_items) m.DrawOverlay();
}

}  // namespace reach::render_detail
