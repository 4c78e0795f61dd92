//! PNG output of `evd picture`: the SVG text the picture code writes is rasterised by resvg, so
//! that the two formats show exactly the same drawing and only one drawing code is kept.

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{Options, Tree};

/// Renders `svg` at its own `width` × `height` (one pixel per user unit of the picture's
/// viewBox) and returns the PNG file's bytes. An error here means the picture code wrote an
/// SVG that resvg does not accept, a bug rather than bad input.
pub fn render(svg: &str) -> Result<Vec<u8>, String> {
    let tree = Tree::from_str(svg, &Options::default()).map_err(|e| format!("SVG: {e}"))?;
    let size = tree.size().to_int_size();
    let mut pixmap = Pixmap::new(size.width(), size.height())
        .ok_or_else(|| format!("cannot allocate {}x{} pixels", size.width(), size.height()))?;
    resvg::render(&tree, Transform::identity(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| format!("PNG: {e}"))
}
