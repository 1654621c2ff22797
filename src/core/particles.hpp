#pragma once
// The particle store: structure of arrays, 2D and 3D from one template.
//
// Every per-particle array is listed once in for_each_field(); output, checkpoints and the
// locality reordering all walk that list, so a new field is added in one place. Beside the
// arrays the store holds the table of rigid bodies (coarse-aggregate clusters) that its
// particles' `body` ids index (core/rigid_body.hpp); reordering the particles leaves it as it is.

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/vec.hpp"

namespace freshflow {

/// What a particle is. Wall particles of the first layer take part in the pressure equation;
/// dummy wall particles (deeper layers) only fill the number density and copy the pressure of
/// their nearest first-layer particle. The elementary particles of a coarse-aggregate cluster
/// are fluid particles of the aggregate's phase with a body id: the fluid step moves them like
/// any other, and the rigid update (solvers/rigid_clusters.hpp) then restores the body's shape
/// (thesis 4.3.4).
enum class ParticleType : std::uint8_t { Fluid = 0, Wall = 1, DummyWall = 2 };

inline bool is_wall(ParticleType t) {
  return t == ParticleType::Wall || t == ParticleType::DummyWall;
}

/// How a field is treated when particles are reordered: values move with their particle, and
/// index fields (which name another particle) are also renumbered.
enum class FieldRole { Value, ParticleIndex };

/// Where a particle starts: its position, type and (for walls) its layer and motion.
template <int D>
struct ParticleSeed {
  Vec<D> position = Vec<D>::Zero();
  ParticleType type = ParticleType::Fluid;
  int wall_layer = -1;   ///< 0 for the wall surface's first layer, k for the k-th dummy layer
  int wall_motion = -1;  ///< index of a prescribed wall motion, -1 for a fixed wall
  int material = 0;      ///< phase index (mortar, CA, ...) into the case's materials
  int body = -1;         ///< rigid body (index into Particles::bodies), -1 for none
};

template <int D>
struct Particles {
  std::vector<Vec<D>> position;
  std::vector<Vec<D>> velocity;
  std::vector<double> pressure;
  std::vector<double> number_density;
  std::vector<ParticleType> type;
  std::vector<std::int32_t> wall_layer;
  std::vector<std::int32_t> wall_motion;
  std::vector<std::int32_t> pressure_source;  ///< whose pressure a particle takes (dummies)
  std::vector<std::uint8_t> free_surface;
  std::vector<std::uint8_t> material;  ///< the phase: index into the case's materials
  std::vector<std::int32_t> body;      ///< rigid body index into `bodies`, -1 when none
  /// A rigid member's place in its body's reference frame, s_i = R(q)^T (r_i - r_g); zero for
  /// particles of no body. The rigid update places members at r_g + R(q) s_i exactly.
  std::vector<Vec<D>> body_offset;
  std::vector<double> shearing_time;  ///< s in shear failure so far (VGM's t - t_f, (3.18))
  std::vector<double> shear_rate;     ///< 1/s, (3.16), as the solver's last viscosity update saw it
  std::vector<double> viscosity;      ///< Pa s, the law's effective viscosity at that shear rate
  /// Pa s, the harmonic mean of the neighbours' viscosities (4.10), with aggregate only
  std::vector<double> mean_viscosity;
  /// The rigid bodies, indexed by `body`; not a per-particle array.
  std::vector<RigidBody> bodies;

  std::size_t size() const { return position.size(); }

  void add(const ParticleSeed<D>& seed) {
    const auto index = static_cast<std::int32_t>(size());
    position.push_back(seed.position);
    velocity.push_back(Vec<D>::Zero());
    pressure.push_back(0.0);
    number_density.push_back(0.0);
    type.push_back(seed.type);
    wall_layer.push_back(seed.wall_layer);
    wall_motion.push_back(seed.wall_motion);
    pressure_source.push_back(index);
    free_surface.push_back(0);
    material.push_back(static_cast<std::uint8_t>(seed.material));
    body.push_back(seed.body);
    body_offset.push_back(Vec<D>::Zero());
    shearing_time.push_back(0.0);
    shear_rate.push_back(0.0);
    viscosity.push_back(0.0);
    mean_viscosity.push_back(0.0);
  }

  std::size_t count(ParticleType t) const {
    std::size_t n = 0;
    for (auto x : type) n += (x == t);
    return n;
  }

  /// Calls f(name, array, role) for every per-particle array.
  template <class F>
  void for_each_field(F&& f) {
    f(std::string_view{"position"}, position, FieldRole::Value);
    f(std::string_view{"velocity"}, velocity, FieldRole::Value);
    f(std::string_view{"pressure"}, pressure, FieldRole::Value);
    f(std::string_view{"number_density"}, number_density, FieldRole::Value);
    f(std::string_view{"type"}, type, FieldRole::Value);
    f(std::string_view{"wall_layer"}, wall_layer, FieldRole::Value);
    f(std::string_view{"wall_motion"}, wall_motion, FieldRole::Value);
    f(std::string_view{"pressure_source"}, pressure_source, FieldRole::ParticleIndex);
    f(std::string_view{"free_surface"}, free_surface, FieldRole::Value);
    f(std::string_view{"material"}, material, FieldRole::Value);
    f(std::string_view{"body"}, body, FieldRole::Value);
    f(std::string_view{"body_offset"}, body_offset, FieldRole::Value);
    f(std::string_view{"shearing_time"}, shearing_time, FieldRole::Value);
    f(std::string_view{"shear_rate"}, shear_rate, FieldRole::Value);
    f(std::string_view{"viscosity"}, viscosity, FieldRole::Value);
    f(std::string_view{"mean_viscosity"}, mean_viscosity, FieldRole::Value);
  }

  /// Puts particle order[k] at position k for every field; index fields follow their particles.
  void reorder(const std::vector<std::size_t>& order) {
    std::vector<std::int32_t> new_index(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      new_index[order[k]] = static_cast<std::int32_t>(k);
    for_each_field([&](std::string_view, auto& array, FieldRole role) {
      auto old = array;
      for (std::size_t k = 0; k < order.size(); ++k) array[k] = old[order[k]];
      if constexpr (std::is_same_v<std::decay_t<decltype(array)>, std::vector<std::int32_t>>) {
        if (role == FieldRole::ParticleIndex)
          for (auto& v : array) v = new_index[static_cast<std::size_t>(v)];
      }
    });
  }
};

}  // namespace freshflow
