#include "slope_diagram_overlay.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <span>
#include <string>

#include "cspace/geometry/assert.h"
#include "cspace/geometry/helper_threads.h"

namespace cspace::geometry::detail {
namespace {

// Where a point of the sphere lies in a slope diagram: inside the spherical
// face of a vertex, in the interior of the arc of a half-edge (either of the
// pair), or on a node.
struct Location {
  enum Kind { kNone, kFace, kEdge, kNode } kind = kNone;
  int id = -1;
  friend bool operator==(const Location&, const Location&) = default;
};

// A walk's record. Event i is met after piece i; pieces.size() ==
// events.size() + 1. A piece lies inside the face of a vertex (vertex >= 0)
// or runs along the arc of a half-edge in the walk's direction (he >= 0).
struct WalkEvent {
  enum Kind { kCross, kNode } kind;
  int id;  // kCross: the crossed half-edge, its arc from right to left of the walk; kNode: the face
};
struct WalkPiece {
  int vertex = -1;
  int he = -1;
};
struct WalkRecord {
  std::vector<WalkEvent> events;
  std::vector<WalkPiece> pieces;
  std::size_t steps = 0;
  void Clear() {
    events.clear();
    pieces.clear();
  }
};

// The walks of one diagram's arcs kept in the order they were made, to be
// linked into the overlay later: walk k is arc[k], its events
// [event_end[k - 1], event_end[k]) and pieces likewise (0 for k = 0).
struct RecordedWalks {
  std::vector<int> arc;
  std::vector<std::size_t> event_end, piece_end;
  std::vector<WalkEvent> events;
  std::vector<WalkPiece> pieces;
};

// Walks the arc from direction p to direction q (shorter than a half circle)
// through the slope diagram of y, starting at p's location; returns q's.
class ArcWalker {
 public:
  ArcWalker(const ConvexMesh& y, PredicateCounter& counter) : y_(y), counter_(counter) {}

  Location Walk(const SphereDir& p, const SphereDir& q, Location start, WalkRecord& record);

 private:
  const SphereDir& NodeDir(int face) const { return y_.normal[face]; }
  bool FromNode(int face, const SphereDir& q, WalkPiece& piece);
  bool FromEdge(int he, const SphereDir& p, const SphereDir& q, WalkPiece& piece);
  Location StepInFace(const SphereDir& p, const SphereDir& q, WalkPiece& piece, WalkRecord& record);
  Location StepOnArc(const SphereDir& p, const SphereDir& q, WalkPiece& piece, WalkRecord& record);

  const ConvexMesh& y_;
  PredicateCounter& counter_;
  std::vector<int> signs_;
  std::vector<int> outs_;
};

// Leaving node `face` towards q (q not on the node): either along one of its
// arcs (returns the piece on that arc) or into the wedge between two
// consecutive arcs, which is the face of a vertex. The wedges are convex and
// cover the directions around the node, so exactly one matches. The arcs are
// in counter-clockwise order, so the wedge is found by a binary search on
// the angle from the first arc (a node of a face with many edges, such as a
// prism's cap, would otherwise cost its degree on every visit).
bool ArcWalker::FromNode(int face, const SphereDir& q, WalkPiece& piece) {
  const SphereDir& n = NodeDir(face);
  const int begin = y_.face_begin[face], end = y_.face_begin[face + 1];
  auto target = [&](int h) -> const SphereDir& { return NodeDir(y_.face[y_.twin[h]]); };
  const SphereDir& m0 = target(begin);
  // 0 for directions in the half turn [m0, m0 + pi), 1 for the rest.
  auto half = [&](const SphereDir& t) {
    const int o = Orient(n, m0, t, counter_);
    if (o != 0) return o > 0 ? 0 : 1;
    return SideAlong(n, m0, t, counter_) > 0 ? 0 : 1;
  };
  // Whether direction a comes strictly before direction b counter-clockwise from m0.
  auto before = [&](const SphereDir& a, int ha, const SphereDir& b, int hb) {
    return ha != hb ? ha < hb : Orient(n, a, b, counter_) > 0;
  };
  const int hq = half(q);
  // The last arc at or before q: arcs [begin, lo] are not after q.
  int lo = begin, hi = end - 1;
  while (lo < hi) {
    const int mid = lo + (hi - lo + 1) / 2;
    const SphereDir& m = target(mid);
    if (before(q, hq, m, half(m))) {
      hi = mid - 1;
    } else {
      lo = mid;
    }
  }
  const SphereDir& m = target(lo);
  if (Orient(n, m, q, counter_) == 0 && SideAlong(n, m, q, counter_) > 0) {
    piece = {-1, lo};
  } else {
    CSPACE_ASSERT(Orient(n, m, q, counter_) > 0 && Orient(n, q, target(y_.Next(lo)), counter_) > 0);
    piece = {y_.Head(lo), -1};
  }
  return true;
}

// Leaving p, which lies inside the arc of he, towards q.
bool ArcWalker::FromEdge(int he, const SphereDir& p, const SphereDir& q, WalkPiece& piece) {
  const SphereDir& n = NodeDir(y_.face[he]);
  const SphereDir& m = NodeDir(y_.face[y_.twin[he]]);
  const int o = Orient(n, m, q, counter_);
  if (o > 0) {
    piece = {y_.Head(he), -1};
  } else if (o < 0) {
    piece = {y_.tail[he], -1};
  } else {
    piece = {-1, SideAlong(p, m, q, counter_) > 0 ? he : y_.twin[he]};
  }
  return true;
}

Location ArcWalker::Walk(const SphereDir& p, const SphereDir& q, Location start,
                         WalkRecord& record) {
  WalkPiece piece;
  if (start.kind == Location::kNode) {
    if (SameDirection(NodeDir(start.id), q, counter_)) return start;
    CSPACE_ASSERT(FromNode(start.id, q, piece));
  } else if (start.kind == Location::kEdge) {
    FromEdge(start.id, p, q, piece);
  } else {
    piece = {start.id, -1};
  }
  while (true) {
    const Location end =
        piece.vertex >= 0 ? StepInFace(p, q, piece, record) : StepOnArc(p, q, piece, record);
    if (end.kind != Location::kNone) {
      record.pieces.push_back(piece);
      return end;
    }
  }
}

// Inside the face of vertex piece.vertex. The great circle p -> q meets the
// convex face in one arc; around the face boundary (counter-clockwise) the
// node signs s_j = Orient(p, q, node_j) run from - to + where the walk leaves
// (through an arc, or through a node with sign 0) and from + to - where it
// entered, so the exit is found without knowing the entry.
Location ArcWalker::StepInFace(const SphereDir& p, const SphereDir& q, WalkPiece& piece,
                               WalkRecord& record) {
  ++record.steps;
  const int u = piece.vertex;
  const int first = y_.vertex_out[u];
  outs_.clear();
  for (int o = first;;) {
    outs_.push_back(o);
    o = y_.NextAroundTail(o);
    if (o == first) break;
  }
  const int d = static_cast<int>(outs_.size());
  // Signs are computed on demand: the scan stops at the exit, about half way.
  constexpr int kUnknown = 2;
  signs_.assign(d, kUnknown);
  auto sign = [&](int j) {
    j = (j + d) % d;
    if (signs_[j] == kUnknown) signs_[j] = Orient(p, q, NodeDir(y_.face[outs_[j]]), counter_);
    return signs_[j];
  };
  for (int j = 0; j < d; ++j) {
    const int o = outs_[j];
    const int s = sign(j), s_next = sign(j + 1);
    const int s_prev = s == 0 ? sign(j - 1) : 0;
    if (s < 0 && s_next > 0) {
      // Exit through the arc of prev(o), which runs from face(o) to the next node.
      const int e = y_.Prev(o);
      const int t = Orient(NodeDir(y_.face[e]), NodeDir(y_.face[y_.twin[e]]), q, counter_);
      if (t > 0) return {Location::kFace, u};
      if (t == 0) return {Location::kEdge, e};
      record.pieces.push_back(piece);
      record.events.push_back({WalkEvent::kCross, e});
      piece = {y_.tail[e], -1};
      return {};
    }
    if (s == 0 && s_prev < 0 && s_next > 0) {
      const int f = y_.face[o];
      const int t = SideAlong(q, p, NodeDir(f), counter_);
      if (t < 0) return {Location::kFace, u};
      if (t == 0) return {Location::kNode, f};
      record.pieces.push_back(piece);
      record.events.push_back({WalkEvent::kNode, f});
      CSPACE_ASSERT(FromNode(f, q, piece));
      return {};
    }
  }
  CSPACE_ASSERT(false && "no exit from a slope-diagram face");
  return {};
}

// Along the arc of piece.he towards its end node m: q before m ends the walk
// inside the arc, q == m on the node, otherwise the walk passes m.
Location ArcWalker::StepOnArc(const SphereDir& p, const SphereDir& q, WalkPiece& piece,
                              WalkRecord& record) {
  const int h = piece.he;
  const int m = y_.face[y_.twin[h]];
  const int t = SideAlong(q, p, NodeDir(m), counter_);
  if (t < 0) return {Location::kEdge, h};
  if (t == 0) return {Location::kNode, m};
  record.pieces.push_back(piece);
  record.events.push_back({WalkEvent::kNode, m});
  CSPACE_ASSERT(FromNode(m, q, piece));
  return {};
}

// The node of `y` nearest to direction q, by approximate cosines: a start for
// locating q that is never antipodal to it.
int NearestNode(const ConvexMesh& y, const SphereDir& q) {
  auto norm = [](const SphereDir& d) { return std::sqrt(ApproxDot(d, d)); };
  const double qn = norm(q);
  int best = 0;
  double best_cos = -2.0;
  for (int f = 0; f < y.Faces(); ++f) {
    const double c = ApproxDot(y.normal[f], q) / (norm(y.normal[f]) * qn);
    if (c > best_cos) {
      best_cos = c;
      best = f;
    }
  }
  return best;
}

struct HalfEdgeInfo {
  int toward_side;  // 0: a node of A, 1: a node of B
  int toward_face;  // the node at the end of the arc this half-edge lies on
  int slot;         // at a crossing: 0 along A, 1 to B's left node, 2 back along A, 3 to B's right
};

class OverlayBuilder {
 public:
  OverlayBuilder(const ConvexMesh& a, const ConvexMesh& b, const Minkowski3Options& options)
      : a_(a), b_(b), options_(options) {}

  Result<Overlay> Build();

 private:
  Error Failed(Status status) const;  // kCancelled or kLimitExceeded, with its message
  // Both diagrams' walks: A's linked as they are made, B's into walks_b.
  std::optional<Error> WalkBoth(RecordedWalks& walks_b);
  void LinkWalksB(const RecordedWalks& walks_b);
  void AddWalkA(int g, std::span<const WalkEvent> events, std::span<const WalkPiece> pieces);
  void AddWalkB(int g, std::span<const WalkEvent> events, std::span<const WalkPiece> pieces);
  int AddEdge(int from, int to, int a_he, int b_he, const HalfEdgeInfo& fwd,
              const HalfEdgeInfo& back);
  int CrossingId(int a_edge, int b_edge) const;
  void SortAround();
  void SortMixedNode(int v, int* first, int* last);
  bool IsCrossing(int v) const { return v >= a_.Faces() + b_.Faces(); }
  int BNode(int face) const { return alias_b_[face]; }

  const ConvexMesh& a_;
  const ConvexMesh& b_;
  const Minkowski3Options& options_;
  PredicateCounter counter_;
  Overlay o_;
  std::vector<HalfEdgeInfo> info_;
  std::vector<Location> loc_a_, loc_b_;  // A's nodes in SD(B), B's nodes in SD(A)
  std::vector<int> alias_b_;             // B node -> overlay vertex
  // Crossings, numbered in the order the walks of A's arcs meet them, so each
  // A edge's crossings are consecutive: [a_cross_begin_[e], + a_cross_count_[e]).
  std::vector<int> a_cross_begin_, a_cross_count_;
  std::vector<int> crossing_b_edge_;
  std::vector<int> crossing_left_b_;  // B node left of the A arc's canonical direction
  std::size_t steps_ = 0;
};

int OverlayBuilder::AddEdge(int from, int to, int a_he, int b_he, const HalfEdgeInfo& fwd,
                            const HalfEdgeInfo& back) {
  const int s = static_cast<int>(o_.he.size());
  o_.he.push_back({from, a_he, b_he, -1});
  o_.he.push_back({to, a_he >= 0 ? a_.twin[a_he] : -1, b_he >= 0 ? b_.twin[b_he] : -1, -1});
  info_.push_back(fwd);
  info_.push_back(back);
  return s;
}

int OverlayBuilder::CrossingId(int a_edge, int b_edge) const {
  const int begin = a_cross_begin_[a_edge];
  for (int i = begin; i < begin + a_cross_count_[a_edge]; ++i) {
    if (crossing_b_edge_[i] == b_edge) return a_.Faces() + b_.Faces() + i;
  }
  CSPACE_ASSERT(false && "a crossing found by a walk of B but not by the walk of A");
  return -1;
}

bool SameLocation(const ConvexMesh& y, const Location& l, const Location& r) {
  if (l.kind != r.kind) return false;
  if (l.kind == Location::kEdge) return y.edge[l.id] == y.edge[r.id];
  return l.id == r.id;
}

// The pieces of one arc of A become overlay edges; crossings get their ids
// here, so the walks of B's arcs find them by (A edge, B edge). Pieces along
// an arc of B carry both edges and are made only here.
void OverlayBuilder::AddWalkA(int g, std::span<const WalkEvent> events,
                              std::span<const WalkPiece> pieces) {
  const bool canonical = a_.edge_he[a_.edge[g]] == g;
  const int first_crossing = a_.Faces() + b_.Faces();
  int from = a_.face[g];
  const int end = a_.face[a_.twin[g]];
  const HalfEdgeInfo fwd{0, end, canonical ? 0 : 2}, back{0, a_.face[g], canonical ? 2 : 0};
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    int to = end;
    if (i < events.size()) {
      const WalkEvent& ev = events[i];
      if (ev.kind == WalkEvent::kCross) {
        const int id = static_cast<int>(crossing_left_b_.size());
        to = first_crossing + id;
        if (a_cross_count_[a_.edge[g]]++ == 0) a_cross_begin_[a_.edge[g]] = id;
        crossing_b_edge_.push_back(b_.edge[ev.id]);
        crossing_left_b_.push_back(canonical ? b_.face[b_.twin[ev.id]] : b_.face[ev.id]);
      } else {
        to = a_.Faces() + ev.id;
        CSPACE_ASSERT(alias_b_[ev.id] == to);
      }
    }
    const WalkPiece& piece = pieces[i];
    const int s = AddEdge(from, to, g, piece.he, fwd, back);
    if (o_.start_he < 0) {
      o_.start_he = s;
      o_.start_a = a_.Head(g);
      o_.start_b = piece.vertex >= 0 ? piece.vertex : b_.Head(piece.he);
    }
    from = to;
  }
}

void OverlayBuilder::AddWalkB(int g, std::span<const WalkEvent> events,
                              std::span<const WalkPiece> pieces) {
  const int start_node = b_.face[g], end_node = b_.face[b_.twin[g]];
  const int first_crossing = a_.Faces() + b_.Faces();
  auto slot_toward = [&](int vertex, int node) {
    if (vertex < first_crossing) return -1;
    return crossing_left_b_[vertex - first_crossing] == node ? 1 : 3;
  };
  int from = BNode(start_node);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    int to = BNode(end_node);
    if (i < events.size()) {
      const WalkEvent& ev = events[i];
      to = ev.kind == WalkEvent::kCross ? CrossingId(a_.edge[ev.id], b_.edge[g]) : ev.id;
    }
    if (pieces[i].vertex >= 0) {
      AddEdge(from, to, -1, g, {1, end_node, slot_toward(from, end_node)},
              {1, start_node, slot_toward(to, start_node)});
    }
    from = to;
  }
}

// Walks every arc of x through SD(y) in breadth-first order over x's nodes,
// each walk starting at the location the walk that reached its start node
// found, and hands each to add(h, record) in that order; add returns the
// overlay edges made so far, for the limit and for the working memory asked
// of options.memory (refused: the error). loc: x's nodes' locations in
// SD(y). Only y, x and the arguments are touched, so the walks of the two
// diagrams can run at once.
template <class Add>
Status WalkArcs(const ConvexMesh& x, const ConvexMesh& y, const Minkowski3Options& options,
                PredicateCounter& counter, std::vector<Location>& loc, std::size_t& steps,
                std::optional<Error>& refused, Add&& add) {
  constexpr std::size_t kEdgesPerAsk = std::size_t{1} << 16;
  std::size_t asked = 0;  // edges whose memory was granted
  ArcWalker walker(y, counter);
  WalkRecord record;
  loc.assign(x.Faces(), {});
  const int n0 = NearestNode(y, x.normal[0]);
  loc[0] = walker.Walk(y.normal[n0], x.normal[0], {Location::kNode, n0}, record);
  std::vector<char> walked(x.Edges(), 0);
  std::deque<int> queue{0};
  std::size_t count = 0, edges = 0;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int h = x.face_begin[f]; h < x.face_begin[f + 1]; ++h) {
      if (walked[x.edge[h]]) continue;
      walked[x.edge[h]] = 1;
      if (++count % 256 == 0) {
        if (options.deadline.Expired()) return Status::kCancelled;
        if (edges > options.max_overlay_edges) return Status::kLimitExceeded;
      }
      const int g = x.face[x.twin[h]];
      record.Clear();
      const Location end = walker.Walk(x.normal[f], x.normal[g], loc[f], record);
      if (loc[g].kind == Location::kNone) {
        loc[g] = end;
        queue.push_back(g);
      } else {
        CSPACE_ASSERT(SameLocation(y, loc[g], end));
      }
      edges = add(h, record);
      // Nothing is asked while the edges' memory is below what is never asked.
      while (edges > asked && edges * kSumBytesPerEdge3 >= kUnaskedBytes) {
        refused = TakeMemory(options.memory, kEdgesPerAsk * kSumBytesPerEdge3, options.deadline);
        if (refused) return refused->status;
        asked += kEdgesPerAsk;
      }
    }
  }
  steps += record.steps;
  return edges > options.max_overlay_edges ? Status::kLimitExceeded : Status::kOk;
}

// Inputs with fewer arcs than this walk both diagrams on one thread: a
// helper's wake-up (tens of microseconds) would cost more than half their walks.
constexpr int kWalkBothAtOnceFrom = 2048;

// Counter-clockwise order around a node where arcs of both diagrams meet:
// directions split into the half turn starting at the first one and the
// other half, then ordered by orientation within each half (every half turn
// is shorter than a half circle, so Orient orders it).
void OverlayBuilder::SortMixedNode(int v, int* first, int* last) {
  const SphereDir& n = v < a_.Faces() ? a_.normal[v] : b_.normal[v - a_.Faces()];
  auto dir = [&](int s) -> const SphereDir& {
    const HalfEdgeInfo& i = info_[s];
    return i.toward_side == 0 ? a_.normal[i.toward_face] : b_.normal[i.toward_face];
  };
  const SphereDir& t0 = dir(*first);
  auto half = [&](const SphereDir& t) {
    const int o = Orient(n, t0, t, counter_);
    if (o != 0) return o > 0 ? 0 : 1;
    return SideAlong(n, t0, t, counter_) > 0 ? 0 : 1;
  };
  std::sort(first, last, [&](int l, int r) {
    const SphereDir& dl = dir(l);
    const SphereDir& dr = dir(r);
    const int hl = half(dl), hr = half(dr);
    if (hl != hr) return hl < hr;
    return Orient(n, dl, dr, counter_) > 0;
  });
  for (int* it = first; it + 1 < last; ++it) {
    CSPACE_ASSERT(Orient(n, dir(*it), dir(*(it + 1)), counter_) != 0 ||
                  SideAlong(n, dir(*it), dir(*(it + 1)), counter_) < 0);
  }
}

void OverlayBuilder::SortAround() {
  const int half_edges = static_cast<int>(o_.he.size());
  o_.out_begin.assign(o_.vertices + 1, 0);
  for (int s = 0; s < half_edges; ++s) ++o_.out_begin[o_.he[s].origin + 1];
  for (int v = 0; v < o_.vertices; ++v) o_.out_begin[v + 1] += o_.out_begin[v];
  o_.out.resize(half_edges);
  std::vector<int> fill(o_.out_begin.begin(), o_.out_begin.end() - 1);
  for (int s = 0; s < half_edges; ++s) o_.out[fill[o_.he[s].origin]++] = s;
  for (int v = 0; v < o_.vertices; ++v) {
    int* first = o_.out.data() + o_.out_begin[v];
    int* last = o_.out.data() + o_.out_begin[v + 1];
    if (first == last) continue;
    if (IsCrossing(v)) {
      CSPACE_ASSERT(last - first == 4);
      std::sort(first, last, [&](int l, int r) { return info_[l].slot < info_[r].slot; });
      for (int k = 0; k < 4; ++k) CSPACE_ASSERT(info_[first[k]].slot == k);
      continue;
    }
    const bool only_a = std::all_of(first, last, [&](int s) { return o_.he[s].b_he < 0; });
    const bool only_b = std::all_of(first, last, [&](int s) { return o_.he[s].a_he < 0; });
    if (only_a) {
      std::sort(first, last, [&](int l, int r) { return o_.he[l].a_he < o_.he[r].a_he; });
    } else if (only_b) {
      std::sort(first, last, [&](int l, int r) { return o_.he[l].b_he < o_.he[r].b_he; });
    } else {
      SortMixedNode(v, first, last);
    }
  }
  std::vector<int> rank(half_edges);
  for (int v = 0; v < o_.vertices; ++v) {
    for (int k = o_.out_begin[v]; k < o_.out_begin[v + 1]; ++k) rank[o_.out[k]] = k;
  }
  // The face left of s continues, at s's head, with the half-edge just
  // clockwise of s's twin.
  for (int s = 0; s < half_edges; ++s) {
    const int t = s ^ 1;
    const int v = o_.he[t].origin;
    const int begin = o_.out_begin[v], deg = o_.out_begin[v + 1] - begin;
    o_.he[s].next = o_.out[begin + (rank[t] - begin + deg - 1) % deg];
  }
}

Error OverlayBuilder::Failed(Status status) const {
  if (status == Status::kCancelled) {
    return Error{status, "Minkowski sum 3D: the deadline passed during the overlay", {}};
  }
  return Error{status,
               "Minkowski sum 3D: the sum has more than " +
                   std::to_string(options_.max_overlay_edges) + " edges",
               {},
               Limit::kOverlayEdges3d};
}

// B's arcs through SD(A) are walked beside A's (RunPair) and kept in
// walks_b; they are linked after A's, which number the crossings that B's
// look up (LinkWalksB).
std::optional<Error> OverlayBuilder::WalkBoth(RecordedWalks& walks_b) {
  PredicateCounter counter_b;
  std::size_t steps_b = 0;
  Status status_a = Status::kOk, status_b = Status::kOk;
  std::optional<Error> refused_a, refused_b;
  auto walk_a = [&] {
    status_a = WalkArcs(a_, b_, options_, counter_, loc_a_, steps_, refused_a,
                        [&](int h, const WalkRecord& r) {
                          AddWalkA(h, r.events, r.pieces);
                          return o_.he.size() / 2;
                        });
  };
  auto walk_b = [&] {
    status_b = WalkArcs(
        b_, a_, options_, counter_b, loc_b_, steps_b, refused_b, [&](int h, const WalkRecord& r) {
          walks_b.arc.push_back(h);
          walks_b.events.insert(walks_b.events.end(), r.events.begin(), r.events.end());
          walks_b.pieces.insert(walks_b.pieces.end(), r.pieces.begin(), r.pieces.end());
          walks_b.event_end.push_back(walks_b.events.size());
          walks_b.piece_end.push_back(walks_b.pieces.size());
          return walks_b.pieces.size();  // each piece makes at most one edge
        });
  };
  if (a_.Edges() + b_.Edges() >= kWalkBothAtOnceFrom) {
    RunPair(walk_a, walk_b);
  } else {
    walk_a();
    if (status_a == Status::kOk) walk_b();
  }
  for (const std::optional<Error>* refused : {&refused_a, &refused_b}) {
    if (*refused) {
      Error e = **refused;
      e.message = "Minkowski sum 3D: " + e.message;
      return e;
    }
  }
  if (status_a != Status::kOk) return Failed(status_a);
  if (status_b != Status::kOk) return Failed(status_b);
  counter_.exact += counter_b.exact;
  steps_ += steps_b;
  return std::nullopt;
}

void OverlayBuilder::LinkWalksB(const RecordedWalks& walks_b) {
  for (std::size_t k = 0; k < walks_b.arc.size(); ++k) {
    const std::size_t e0 = k == 0 ? 0 : walks_b.event_end[k - 1];
    const std::size_t p0 = k == 0 ? 0 : walks_b.piece_end[k - 1];
    AddWalkB(walks_b.arc[k],
             std::span<const WalkEvent>(walks_b.events).subspan(e0, walks_b.event_end[k] - e0),
             std::span<const WalkPiece>(walks_b.pieces).subspan(p0, walks_b.piece_end[k] - p0));
  }
}

Result<Overlay> OverlayBuilder::Build() {
  alias_b_.resize(b_.Faces());
  // Every arc gives at least one overlay edge and each crossing two more:
  // about 4 (e_A + e_B) half-edges for inputs of similar density.
  const std::size_t expected = 4 * static_cast<std::size_t>(a_.Edges() + b_.Edges());
  o_.he.reserve(expected);
  info_.reserve(expected);
  a_cross_begin_.assign(a_.Edges(), 0);
  a_cross_count_.assign(a_.Edges(), 0);
  for (int f = 0; f < b_.Faces(); ++f) alias_b_[f] = a_.Faces() + f;
  RecordedWalks walks_b;
  if (std::optional<Error> failed = WalkBoth(walks_b)) return *failed;
  for (int f = 0; f < a_.Faces(); ++f) {
    if (loc_a_[f].kind == Location::kNode) {
      alias_b_[loc_a_[f].id] = f;
      ++o_.stats.coincident_nodes;
    } else if (loc_a_[f].kind == Location::kEdge) {
      ++o_.stats.nodes_on_arcs;
    }
  }
  LinkWalksB(walks_b);
  if (o_.he.size() / 2 > options_.max_overlay_edges) return Failed(Status::kLimitExceeded);
  for (int f = 0; f < b_.Faces(); ++f) {
    if (loc_b_[f].kind == Location::kNode) {
      CSPACE_ASSERT(alias_b_[f] == loc_b_[f].id);
    } else {
      CSPACE_ASSERT(alias_b_[f] == a_.Faces() + f);
      if (loc_b_[f].kind == Location::kEdge) ++o_.stats.nodes_on_arcs;
    }
  }
  o_.vertices = a_.Faces() + b_.Faces() + static_cast<int>(crossing_left_b_.size());
  if (options_.deadline.Expired()) return Failed(Status::kCancelled);
  SortAround();
  o_.stats.crossings = crossing_left_b_.size();
  for (std::size_t s = 0; s < o_.he.size(); s += 2) {
    if (o_.he[s].a_he >= 0 && o_.he[s].b_he >= 0) ++o_.stats.overlapping_arcs;
  }
  o_.stats.walk_steps = steps_;
  o_.stats.exact_fallbacks = counter_.exact;
  o_.stats.overlay_edges = o_.he.size() / 2;
  for (int v = 0; v < o_.vertices; ++v) {
    if (o_.out_begin[v + 1] > o_.out_begin[v]) ++o_.stats.overlay_vertices;
  }
  return std::move(o_);
}

}  // namespace

Result<Overlay> OverlaySlopeDiagrams(const ConvexMesh& a, const ConvexMesh& b,
                                     const Minkowski3Options& options) {
  return OverlayBuilder(a, b, options).Build();
}

}  // namespace cspace::geometry::detail
