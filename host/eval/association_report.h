#pragma once
// The association's scores as `odam eval --assignments` and `odam run` print and write them:
// the matching accuracy, then the identity scores with a row per ground-truth object.
#include <string>

#include <nlohmann/json.hpp>

#include "host/eval/association.h"
#include "host/eval/identity.h"

namespace odam::eval {

std::string format_association(const AssociationScore& accuracy, const IdentityScore& identity);

// {"accuracy", "correct", "counted", "idf1", "idp", "idr", "idtp", "object_frames",
// "track_frames", "switches", "fragmentations", "objects": [{"instance", "frames", "tracks",
// "identity_track", "on_identity", "elsewhere", "dropped", "switches", "fragmentations"}]}
nlohmann::ordered_json association_json(const AssociationScore& accuracy, const IdentityScore& identity);

}  // namespace odam::eval
