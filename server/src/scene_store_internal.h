#pragma once
// What the two scene stores (scene_store.cpp, scene_store_postgres.cpp) share.

#include <string>

namespace cspace::server::internal {

// Now as ISO 8601 UTC, to the second.
std::string NowIso();
// 16 hex digits from the OS entropy source: unguessable enough that ids are
// not a way to enumerate scenes.
std::string NewSceneId();

}  // namespace cspace::server::internal
