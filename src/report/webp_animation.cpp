#include "report/webp_animation.hpp"
#include "util/atomic_file.hpp"

#include <webp/encode.h>
#include <webp/mux.h>

#include <memory>
#include <stdexcept>

namespace shadowfit {

void writeAnimatedWebp(const std::string& path, const std::vector<Image>& frames, int frameMs) {
  if (frames.empty()) throw std::invalid_argument("an animation needs at least one frame");
  const int w = frames.front().width, h = frames.front().height;
  WebPAnimEncoderOptions options;
  WebPConfig config;
  if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&config))
    throw IoError("cannot write " + path + ": libwebp version mismatch");
  options.anim_params.loop_count = 0;  // forever
  config.lossless = 1;
  config.method = 2;  // fast; error maps compress well at any effort
  const std::unique_ptr<WebPAnimEncoder, void (*)(WebPAnimEncoder*)> encoder(WebPAnimEncoderNew(w, h, &options),
                                                                             WebPAnimEncoderDelete);
  if (!encoder) throw IoError("cannot write " + path + ": cannot start the WebP encoder");
  int timestamp = 0;
  for (const Image& frame : frames) {
    if (frame.width != w || frame.height != h) throw std::invalid_argument("animation frames differ in size");
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) throw IoError("cannot write " + path + ": libwebp version mismatch");
    picture.use_argb = 1;
    picture.width = w;
    picture.height = h;
    const bool ok = WebPPictureImportRGBA(&picture, frame.rgba.data(), 4 * w) &&
                    WebPAnimEncoderAdd(encoder.get(), &picture, timestamp, &config);
    WebPPictureFree(&picture);
    if (!ok) throw IoError("cannot write " + path + ": " + WebPAnimEncoderGetError(encoder.get()));
    timestamp += frameMs;
  }
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAdd(encoder.get(), nullptr, timestamp, nullptr) || !WebPAnimEncoderAssemble(encoder.get(), &data))
    throw IoError("cannot write " + path + ": " + WebPAnimEncoderGetError(encoder.get()));
  const std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
  WebPDataClear(&data);
  writeFileAtomically(path, bytes);
}

}  // namespace shadowfit
