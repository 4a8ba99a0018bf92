// The files a gallery page carries inline (embedded by tools/gallery/CMakeLists.txt).
#pragma once

namespace fenyx::gallery {

extern const char kGalleryJs[];     // tools/gallery/gallery.js
extern const char kGalleryCss[];    // tools/gallery/gallery.css
extern const char kFenyxWebGlJs[];  // runtime/web/fenyx_webgl.js

}  // namespace fenyx::gallery
