#include "host/detector/checkpoint_meta.h"

#include "host/core/error.h"

namespace odam::detector {

namespace {

uint32_t positive(const io::pickle::Value& meta, const char* key, uint32_t fallback, const std::string& file) {
  const io::pickle::Value* v = meta.find(key);
  if (!v) return fallback;
  const auto* i = v->get_if<int64_t>();
  if (!i || *i <= 0 || *i > 100000)
    throw Error(file + ": odam_meta." + key + " is " + (i ? std::to_string(*i) : std::string(v->describe())) +
                ", expected a positive int");
  return uint32_t(*i);
}

}  // namespace

CheckpointMeta read_meta(const io::pickle::Value& root, const std::string& file) {
  CheckpointMeta m;
  const io::pickle::Value* meta = root.get_if<io::pickle::Dict>() ? root.find("odam_meta") : nullptr;
  if (!meta) return m;
  if (!meta->get_if<io::pickle::Dict>()) throw Error(file + ": odam_meta is " + meta->describe() + ", expected a dict");
  // odam's checkpoints from before the released camera azimuth have bins a quarter turn off; read
  // as they are, every object would turn by 90 degrees, so they are refused.
  const io::pickle::Value* azimuth = meta->find("azimuth");
  const auto* forward = azimuth ? azimuth->get_if<io::pickle::String>() : nullptr;
  if (!forward || forward->text != "forward")
    throw Error(file + ": odam_meta.azimuth is " +
                (forward   ? "'" + forward->text + "'"
                 : azimuth ? std::string(azimuth->describe())
                           : "missing") +
                ", expected 'forward' (a checkpoint trained with odam's old right-axis azimuth: convert it "
                "with tools/python/convert_yaw_convention.py)");
  m.short_side = positive(*meta, "short_side", m.short_side, file);
  m.max_size = positive(*meta, "max_size", m.max_size, file);
  if (const io::pickle::Value* t = meta->find("score_threshold")) {
    const auto* f = t->get_if<double>();
    if (!f || !(*f >= 0 && *f < 1))
      throw Error(file + ": odam_meta.score_threshold is " + (f ? std::to_string(*f) : std::string(t->describe())) +
                  ", expected a float in [0, 1)");
    m.score_threshold = *f;
  }
  if (const io::pickle::Value* yaw = meta->find("yaw")) {
    const auto* s = yaw->get_if<io::pickle::String>();
    if (s && s->text == "camera")
      m.yaw = YawFrame::Camera;
    else if (s && s->text == "allocentric")
      m.yaw = YawFrame::Allocentric;
    else
      throw Error(file + ": odam_meta.yaw is " + (s ? "'" + s->text + "'" : std::string(yaw->describe())) +
                  ", expected 'camera' or 'allocentric'");
  }
  if (const io::pickle::Value* boxes = meta->find("boxes")) {
    const auto* s = boxes->get_if<io::pickle::String>();
    if (!s || (s->text != "modal" && s->text != "amodal"))
      throw Error(file + ": odam_meta.boxes is " + (s ? "'" + s->text + "'" : std::string(boxes->describe())) +
                  ", expected 'modal' or 'amodal'");
    m.amodal_boxes = s->text == "amodal";
  }
  return m;
}

PostprocessOptions postprocess_options(const CheckpointMeta& meta) {
  PostprocessOptions o;
  o.yaw_frame = meta.yaw;
  o.score_threshold = meta.score_threshold;
  return o;
}

}  // namespace odam::detector
