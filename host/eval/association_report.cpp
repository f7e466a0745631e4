#include "host/eval/association_report.h"

#include <cstdio>

namespace odam::eval {

std::string format_association(const AssociationScore& accuracy, const IdentityScore& identity) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "association accuracy: %.3f (%d of %d detections with a known instance)\n",
                accuracy.accuracy(), accuracy.correct, accuracy.counted);
  std::string out = buf;
  std::snprintf(buf, sizeof buf,
                "identity: IDF1 %.3f (IDP %.3f, IDR %.3f: IDTP %d of %d object frames and %d track frames), "
                "%d ID switches, %d fragmentations\n",
                identity.idf1(), identity.idp(), identity.idr(), identity.idtp, identity.object_frames,
                identity.track_frames, identity.switches, identity.fragmentations);
  out += buf;
  // "identity" is the object's track in the identity matching; "elsewhere" its frames on others.
  std::snprintf(buf, sizeof buf, "%8s %6s %6s %8s %6s %9s %7s %8s %5s\n", "instance", "frames", "tracks", "identity",
                "on it", "elsewhere", "dropped", "switches", "frags");
  out += buf;
  for (const ObjectIdentity& o : identity.objects) {
    char track[16] = "-";
    if (o.identity_track >= 0) std::snprintf(track, sizeof track, "%d", o.identity_track);
    std::snprintf(buf, sizeof buf, "%8d %6d %6d %8s %6d %9d %7d %8d %5d\n", o.instance, o.frames, o.tracks, track,
                  o.on_identity, o.elsewhere, o.dropped, o.switches, o.fragmentations);
    out += buf;
  }
  return out;
}

nlohmann::ordered_json association_json(const AssociationScore& accuracy, const IdentityScore& identity) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectIdentity& o : identity.objects)
    objects.push_back({{"instance", o.instance},
                       {"frames", o.frames},
                       {"tracks", o.tracks},
                       {"identity_track", o.identity_track},
                       {"on_identity", o.on_identity},
                       {"elsewhere", o.elsewhere},
                       {"dropped", o.dropped},
                       {"switches", o.switches},
                       {"fragmentations", o.fragmentations}});
  return {{"accuracy", accuracy.accuracy()},
          {"correct", accuracy.correct},
          {"counted", accuracy.counted},
          {"idf1", identity.idf1()},
          {"idp", identity.idp()},
          {"idr", identity.idr()},
          {"idtp", identity.idtp},
          {"object_frames", identity.object_frames},
          {"track_frames", identity.track_frames},
          {"switches", identity.switches},
          {"fragmentations", identity.fragmentations},
          {"objects", objects}};
}

}  // namespace odam::eval
