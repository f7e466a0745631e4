#include "host/detector/recorder.h"
#include "runtime/ops/pool.h"

namespace odam::detector {

FeatureMap Recorder::backbone(const Backbone& w, FeatureMap image) {
  const FeatureMap stem = conv(w.stem, image, true, "backbone.conv1+bn1+relu");
  const rt::ops::Pool2dShape mp{1, stem.height, stem.width, stem.channels, 3, 2, 1};
  FeatureMap x{nullptr, mp.out_height(), mp.out_width(), stem.channels};
  x.tensor = &pool.acquire({1, x.height, x.width, x.channels}, "backbone.maxpool");
  rt::ops::maxpool2d(stream, *stem.tensor, *x.tensor, mp, "backbone.maxpool");
  pool.release(*stem.tensor);

  for (size_t l = 0; l < w.layers.size(); ++l)
    for (size_t b = 0; b < w.layers[l].size(); ++b) {
      const ResidualBlock& blk = w.layers[l][b];
      const std::string p = "backbone.layer" + std::to_string(l + 1) + "." + std::to_string(b) + ".";
      const FeatureMap t1 = conv(blk.conv1, x, true, p + "conv1+bn1+relu");
      FeatureMap last_in = t1;
      if (blk.conv3) {
        last_in = conv(blk.conv2, t1, true, p + "conv2+bn2+relu");
        pool.release(*t1.tensor);
      }
      // The block's output accumulates into its identity branch: the downsample, or x itself.
      FeatureMap identity = blk.downsample ? conv(*blk.downsample, x, false, p + "downsample+bn") : x;
      if (blk.conv3)
        conv(*blk.conv3, last_in, true, p + "conv3+bn3+residual+relu", &identity);
      else
        conv(blk.conv2, last_in, true, p + "conv2+bn2+residual+relu", &identity);
      pool.release(*last_in.tensor);
      if (blk.downsample) pool.release(*x.tensor);
      x = identity;
    }
  return x;
}

}  // namespace odam::detector
