#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

namespace brepscope::topology {

/// A typed index into one of a Model's arenas. Ids are plain 32-bit indices: a model is
/// copied, serialised and iterated by copying vectors, and two ids of different kinds never
/// convert into each other. A default-constructed id is invalid.
template <class Tag>
class Id {
  public:
    using value_type = std::uint32_t;
    static constexpr value_type kInvalidValue = std::numeric_limits<value_type>::max();

    constexpr Id() = default;
    constexpr explicit Id(value_type value) : value_(value) {}
    static constexpr Id from_index(std::size_t index) { return Id(static_cast<value_type>(index)); }

    constexpr value_type value() const { return value_; }
    constexpr std::size_t index() const { return value_; }
    constexpr bool valid() const { return value_ != kInvalidValue; }

    friend constexpr bool operator==(Id, Id) = default;
    friend constexpr auto operator<=>(Id, Id) = default;

  private:
    value_type value_ = kInvalidValue;
};

// clang-format off
struct VertexTag; struct EdgeTag; struct HalfEdgeTag; struct LoopTag; struct FaceTag;
struct ShellTag; struct SolidTag; struct InstanceTag; struct CurveTag; struct SurfaceTag;
struct PCurveTag;
// clang-format on

using VertexId = Id<VertexTag>;
using EdgeId = Id<EdgeTag>;
using HalfEdgeId = Id<HalfEdgeTag>;
using LoopId = Id<LoopTag>;
using FaceId = Id<FaceTag>;
using ShellId = Id<ShellTag>;
using SolidId = Id<SolidTag>;
using InstanceId = Id<InstanceTag>;
using CurveId = Id<CurveTag>;
using SurfaceId = Id<SurfaceTag>;
using PCurveId = Id<PCurveTag>;

/// The kind of entity an EntityRef names (diagnostics, source-id tables).
enum class EntityKind : std::uint8_t {
    vertex,
    edge,
    half_edge,
    loop,
    face,
    shell,
    solid,
    instance,
    curve,
    surface,
    pcurve,
};
inline constexpr std::size_t kEntityKindCount = 11;

/// "vertex", "edge", "half_edge", ...
std::string_view to_string(EntityKind kind);

/// Any entity of a model, by kind and index; ordered (kind first) for deterministic reports.
struct EntityRef {
    EntityKind kind = EntityKind::vertex;
    std::uint32_t index = std::numeric_limits<std::uint32_t>::max();

    friend constexpr bool operator==(const EntityRef&, const EntityRef&) = default;
    friend constexpr auto operator<=>(const EntityRef&, const EntityRef&) = default;
};

constexpr EntityRef ref(VertexId id) {
    return {EntityKind::vertex, id.value()};
}
constexpr EntityRef ref(EdgeId id) {
    return {EntityKind::edge, id.value()};
}
constexpr EntityRef ref(HalfEdgeId id) {
    return {EntityKind::half_edge, id.value()};
}
constexpr EntityRef ref(LoopId id) {
    return {EntityKind::loop, id.value()};
}
constexpr EntityRef ref(FaceId id) {
    return {EntityKind::face, id.value()};
}
constexpr EntityRef ref(ShellId id) {
    return {EntityKind::shell, id.value()};
}
constexpr EntityRef ref(SolidId id) {
    return {EntityKind::solid, id.value()};
}
constexpr EntityRef ref(InstanceId id) {
    return {EntityKind::instance, id.value()};
}
constexpr EntityRef ref(CurveId id) {
    return {EntityKind::curve, id.value()};
}
constexpr EntityRef ref(SurfaceId id) {
    return {EntityKind::surface, id.value()};
}
constexpr EntityRef ref(PCurveId id) {
    return {EntityKind::pcurve, id.value()};
}

}  // namespace brepscope::topology
