#include "cases/taylor_couette/taylor_couette.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <variant>

#include "cases/container.hpp"
#include "core/neighbor_search.hpp"
#include "io/atomic_file.hpp"
#include "models/kernels/lattice_sums.hpp"
#include "solvers/corrected_gradient.hpp"

namespace freshflow {
namespace {

/// A ring of round(2 pi r / l0) particles of radius r about the z axis, at height z in 3D.
template <int D>
void add_ring(Particles<D>& particles, double radius, double spacing, double z,
              ParticleSeed<D> seed) {
  const int count =
      std::max(3, static_cast<int>(std::lround(2.0 * std::numbers::pi * radius / spacing)));
  for (int m = 0; m < count; ++m) {  // rings unstaggered: radially aligned, like n0's lattice
    const double angle = 2.0 * std::numbers::pi * m / count;
    seed.position = Vec<D>::Zero();
    seed.position[0] = radius * std::cos(angle);
    seed.position[1] = radius * std::sin(angle);
    if constexpr (D == 3) seed.position[2] = z;
    particles.add(seed);
  }
}

/// The torque per length carried by the fluid's shear stress across the cylinder of radius r,
/// T(r) = -2 pi r^2 tau_rtheta(r) (the torque that drives the inner cylinder; in steady flow the
/// same on every r, docs/taylor_couette.md), at fluid particle i: tau = 2 mu(gamma_dot) D with D
/// the symmetric part of the corrected velocity gradient (shear_rate.hpp) and mu the case's
/// rheology at that shear rate, tau_rtheta = e_r . tau . e_theta.
template <int D>
double shear_stress_torque(std::size_t i, const Particles<D>& p, const MpsKernel& kernel,
                           double plain_coefficient, const NeighborSearch<D>& search,
                           const Rheology& law, const std::vector<std::uint8_t>& lids) {
  const auto grad = corrected_velocity_gradient<D>(
      i, p.position, p.velocity, search.neighbors(i), [&](double r) { return kernel.weight(r); },
      plain_coefficient, &lids);
  const Eigen::Matrix<double, D, D> rate = 0.5 * (grad + grad.transpose());
  const double mu =
      effective_viscosity(law, {shear_rate<D>(grad), p.pressure[i], p.shearing_time[i]});
  const auto& x = p.position[i];
  const double r = std::hypot(x[0], x[1]);
  Vec<D> e_r = Vec<D>::Zero(), e_t = Vec<D>::Zero();
  e_r[0] = x[0] / r, e_r[1] = x[1] / r;
  e_t[0] = -x[1] / r, e_t[1] = x[0] / r;
  const double tau_rt = 2.0 * mu * e_r.dot(rate * e_t);
  return -2.0 * std::numbers::pi * r * r * tau_rt;
}

template <int D>
class TaylorCouetteProbe final : public Probe<D> {
 public:
  TaylorCouetteProbe(const TaylorCouetteParams& p, const CouetteCell& cell,
                     const TaylorCouetteStress& stress)
      : params_(p), cell_(cell), theory_(cell), stress_(stress) {}

  void after_step(const StepView<D>& view) override {
    spacing_ = view.spacing;
    // Per length of cylinder: in 3D the reactions are the whole cell's.
    const double length = D == 3 ? params_.height : 1.0;
    if (!view.wall_reactions.empty()) wall_torque_ = -view.wall_reactions[0].torque / length;
    if (view.wall_reactions.size() > 1) outer_torque_ = view.wall_reactions[1].torque / length;
    const bool last = view.time >= view.end_time - 0.5 * view.time_step;
    const bool averaging = view.time >= 0.8 * view.end_time - 0.5 * view.time_step;
    if (view.step % 10 == 0 || last) {
      bin(view.particles);
      measure_torque(view.particles, averaging);
    }
    if (averaging) {
      wall_torque_sum_ += wall_torque_;
      ++wall_torque_samples_;
    }
  }

  std::vector<std::string> columns() const override {
    return {"torque_per_length_n_m", "wall_reaction_torque_per_length_n_m",
            "outer_torque_per_length_n_m"};
  }
  std::vector<double> values() const override { return {torque_, wall_torque_, outer_torque_}; }

  void summarize(nlohmann::json& s) const override {
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < radius_.size(); ++k) {
      const double exact = theory_.velocity(radius_[k]);
      num += (speed_[k] - exact) * (speed_[k] - exact);
      den += exact * exact;
    }
    s["velocity_profile_rel_l2_error"] = den > 0 ? std::sqrt(num / den) : 0.0;
    s["theory"]["velocity_profile_rel_l2_error"] = 0.0;
    s["torque_per_length_n_m"] = torque_samples_ ? torque_sum_ / torque_samples_ : torque_;
    s["theory"]["torque_per_length_n_m"] = theory_.torque();
    // Diagnostic: the torque of the viscous term's wall reactions (mu du/dr traction, see
    // docs/taylor_couette.md), not the fluid's stress.
    s["wall_reaction_torque_per_length_n_m"] =
        wall_torque_samples_ ? wall_torque_sum_ / wall_torque_samples_ : wall_torque_;
    if (theory_.yield_radius() < params_.outer_radius) {
      // Where the profile first falls below 1 % of the inner wall speed.
      const double still = 0.01 * params_.inner_omega * params_.inner_radius;
      double r_y = params_.outer_radius;
      for (std::size_t k = 0; k < radius_.size(); ++k)
        if (std::abs(speed_[k]) < still) {
          r_y = radius_[k];
          break;
        }
      s["yield_radius_m"] = r_y;
      s["theory"]["yield_radius_m"] = theory_.yield_radius();
      // What the regularization (3.17) alone changes: the exact solution of the regularized
      // law, its profile's rel. L2 distance from the ideal one on the same bins, its torque,
      // and the same 1 % criterion applied to it.
      // The run's own distance from that solution (the discretization's share of the error),
      // relative to the regularized profile.
      if (cell_.regularization > 0.0) {
        const RegularizedCouetteTheory reg(cell_);
        double rnum = 0.0, rden = 0.0, snum = 0.0, sden = 0.0;
        for (std::size_t k = 0; k < radius_.size(); ++k) {
          const double r = radius_[k], regularized = reg.velocity(r);
          const double exact = theory_.velocity(r), d = regularized - exact;
          rnum += d * d, rden += exact * exact;
          snum += (speed_[k] - regularized) * (speed_[k] - regularized);
          sden += regularized * regularized;
        }
        s["velocity_profile_rel_l2_error_vs_regularized"] = sden > 0 ? std::sqrt(snum / sden) : 0.0;
        auto& t = s["theory"]["regularized"];
        t["velocity_profile_rel_l2_error"] = rden > 0 ? std::sqrt(rnum / rden) : 0.0;
        t["torque_per_length_n_m"] = reg.torque();
        t["yield_radius_m"] = reg.still_radius(0.01);
      }
    }
  }

  void write_profiles(const std::filesystem::path& dir) const override {
    std::string csv = "r_m,u_sim_m_s,u_theory_m_s\n";
    for (std::size_t k = 0; k < radius_.size(); ++k)
      csv += fmt::format("{:.9g},{:.9g},{:.9g}\n", radius_[k], speed_[k],
                         theory_.velocity(radius_[k]));
    io::write_file_atomically((dir / "taylor_couette.csv").string(), csv);
    // T(r) = -2 pi r^2 tau_rtheta, binned like the profile, averaged over the last 20 %.
    std::string tcsv = "r_m,torque_sim_n_m_per_m,torque_theory_n_m_per_m\n";
    for (std::size_t k = 0; k < torque_bin_count_.size(); ++k)
      if (torque_bin_count_[k] > 0)
        tcsv += fmt::format("{:.9g},{:.9g},{:.9g}\n", torque_bin_r_[k] / torque_bin_count_[k],
                            torque_bin_sum_[k] / torque_bin_count_[k], theory_.torque());
    io::write_file_atomically((dir / "taylor_couette_torque.csv").string(), tcsv);
  }

  void save(io::ByteWriter& out) const override {
    out.put(spacing_), out.put(torque_), out.put(torque_sum_), out.put(outer_torque_);
    out.put(torque_samples_), out.put(radius_), out.put(speed_);
    out.put(wall_torque_), out.put(wall_torque_sum_), out.put(wall_torque_samples_);
    out.put(torque_bin_r_), out.put(torque_bin_sum_), out.put(torque_bin_count_);
  }
  void restore(io::ByteReader& in) override {
    in.get(spacing_), in.get(torque_), in.get(torque_sum_), in.get(outer_torque_);
    in.get(torque_samples_), in.get(radius_), in.get(speed_);
    in.get(wall_torque_), in.get(wall_torque_sum_), in.get(wall_torque_samples_);
    in.get(torque_bin_r_), in.get(torque_bin_sum_), in.get(torque_bin_count_);
  }

 private:
  /// Mean circumferential velocity and mean radius of the fluid in bins one spacing wide.
  void bin(const Particles<D>& p) {
    const int bins =
        static_cast<int>(std::lround((params_.outer_radius - params_.inner_radius) / spacing_));
    std::vector<double> r_sum(bins, 0.0), u_sum(bins, 0.0), count(bins, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != ParticleType::Fluid) continue;
      const double r = std::hypot(p.position[i][0], p.position[i][1]);
      const int k = static_cast<int>(std::floor((r - params_.inner_radius) / spacing_));
      if (k < 0 || k >= bins) continue;
      r_sum[k] += r;
      u_sum[k] += (p.position[i][0] * p.velocity[i][1] - p.position[i][1] * p.velocity[i][0]) / r;
      count[k] += 1.0;
    }
    radius_.clear();
    speed_.clear();
    for (int k = 0; k < bins; ++k)
      if (count[k] > 0)
        radius_.push_back(r_sum[k] / count[k]), speed_.push_back(u_sum[k] / count[k]);
  }

  /// The shear-stress torque T(r) at every fluid particle whose gradient stencil (radius re)
  /// holds fluid only, i.e. more than re from both walls; torque_ is their mean. In the
  /// averaging window the mean and the per-bin values are accumulated.
  void measure_torque(const Particles<D>& p, bool averaging) {
    if (!search_) {
      kernel_ = MpsKernel{stress_.number_density_radius * spacing_};
      plain_coefficient_ = D / lattice_number_density<D>(spacing_, kernel_);
      Box<D> box = bounding_box(p, 2.0 * spacing_);
      search_.emplace(box, kernel_.re);
    }
    std::vector<std::uint8_t> needs(p.size(), 0), lids(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      needs[i] = p.type[i] == ParticleType::Fluid;
      lids[i] = is_wall(p.type[i]) && p.wall_motion[i] < 0;  // 3D: the fixed lids, left out
    }
    if (search_->build(p.position, needs)) return;  // a particle left the box: no sample
    const double margin = stress_.number_density_radius * spacing_;
    const int bins =
        static_cast<int>(std::lround((params_.outer_radius - params_.inner_radius) / spacing_));
    if (torque_bin_count_.empty())
      torque_bin_r_.assign(bins, 0.0), torque_bin_sum_ = torque_bin_r_,
                                       torque_bin_count_ = torque_bin_r_;
    double sum = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!needs[i]) continue;
      const double r = std::hypot(p.position[i][0], p.position[i][1]);
      const int k = static_cast<int>(std::floor((r - params_.inner_radius) / spacing_));
      const bool interior = r > params_.inner_radius + margin && r < params_.outer_radius - margin;
      if (!interior && !averaging) continue;
      const double t =
          shear_stress_torque(i, p, kernel_, plain_coefficient_, *search_, stress_.rheology, lids);
      if (interior) sum += t, ++count;
      if (averaging && k >= 0 && k < bins)
        torque_bin_r_[k] += r, torque_bin_sum_[k] += t, torque_bin_count_[k] += 1.0;
    }
    if (count == 0) return;
    torque_ = sum / count;
    if (averaging) torque_sum_ += torque_, ++torque_samples_;
  }

  TaylorCouetteParams params_;
  CouetteCell cell_;
  CouetteTheory theory_;
  TaylorCouetteStress stress_;
  MpsKernel kernel_{0.0};           // the stress stencil: MPS weight of radius re (3.3)
  double plain_coefficient_ = 0.0;  // d/n0, for a stencil too thin to invert
  std::optional<NeighborSearch<D>> search_;
  double spacing_ = 0.0;
  double torque_ = 0.0, torque_sum_ = 0.0, outer_torque_ = 0.0;
  long torque_samples_ = 0;
  double wall_torque_ = 0.0, wall_torque_sum_ = 0.0;
  long wall_torque_samples_ = 0;
  std::vector<double> radius_, speed_;
  std::vector<double> torque_bin_r_, torque_bin_sum_, torque_bin_count_;
};

}  // namespace

template <int D>
CaseParticles<D> build_taylor_couette(const TaylorCouetteParams& p, double spacing, int layers) {
  CaseParticles<D> out;
  const int fluid_rings =
      static_cast<int>(std::lround((p.outer_radius - p.inner_radius) / spacing));
  const int fluid_levels = D == 3 ? static_cast<int>(std::lround(p.height / spacing)) : 1;
  std::vector<double> wall_radii[2];  // the inner and the outer cylinder's ring radii
  for (int k = 0; k < layers; ++k) {
    const double inner = p.inner_radius - (k + 0.5) * spacing;
    if (inner > 0.25 * spacing) wall_radii[0].push_back(inner);
    wall_radii[1].push_back(p.outer_radius + (k + 0.5) * spacing);
  }
  for (int level = 0; level < fluid_levels; ++level) {
    const double z = (level + 0.5) * spacing;
    ParticleSeed<D> fluid;
    for (int k = 0; k < fluid_rings; ++k)
      add_ring(out.particles, p.inner_radius + (k + 0.5) * spacing, spacing, z, fluid);
    for (int c = 0; c < 2; ++c)
      for (std::size_t k = 0; k < wall_radii[c].size(); ++k) {
        ParticleSeed<D> wall;
        wall.type = k == 0 ? ParticleType::Wall : ParticleType::DummyWall;
        wall.wall_layer = static_cast<int>(k);
        wall.wall_motion = c;
        add_ring(out.particles, wall_radii[c][k], spacing, z, wall);
      }
  }
  if constexpr (D == 3) {  // fixed lids below and above, across fluid and cylinder walls alike
    std::vector<double> radii;
    for (double r : wall_radii[0]) radii.push_back(r);
    for (int k = 0; k < fluid_rings; ++k) radii.push_back(p.inner_radius + (k + 0.5) * spacing);
    for (double r : wall_radii[1]) radii.push_back(r);
    for (int k = 0; k < layers; ++k) {
      ParticleSeed<D> lid;
      lid.type = k == 0 ? ParticleType::Wall : ParticleType::DummyWall;
      lid.wall_layer = k;
      for (double z : {-(k + 0.5) * spacing, fluid_levels * spacing + (k + 0.5) * spacing})
        for (double r : radii) add_ring(out.particles, r, spacing, z, lid);
    }
  }
  link_dummy_walls(out.particles, spacing, layers);
  out.domain = bounding_box(out.particles, 2.0 * spacing);
  out.motions = {WallMotion<D>::rotation(Vec<D>::Zero(), p.inner_omega),
                 WallMotion<D>::rotation(Vec<D>::Zero(), p.outer_omega)};
  Vec<D> reference = Vec<D>::Zero();
  reference[0] = p.outer_radius + 0.5 * spacing;
  if constexpr (D == 3) reference[2] = (fluid_levels / 2 + 0.5) * spacing;
  out.pressure_reference = reference;
  return out;
}

template <int D>
std::unique_ptr<Probe<D>> make_taylor_couette_probe(const TaylorCouetteParams& p,
                                                    const CouetteCell& cell,
                                                    const TaylorCouetteStress& stress) {
  return std::make_unique<TaylorCouetteProbe<D>>(p, cell, stress);
}

template CaseParticles<2> build_taylor_couette(const TaylorCouetteParams&, double, int);
template CaseParticles<3> build_taylor_couette(const TaylorCouetteParams&, double, int);
template std::unique_ptr<Probe<2>> make_taylor_couette_probe(const TaylorCouetteParams&,
                                                             const CouetteCell&,
                                                             const TaylorCouetteStress&);
template std::unique_ptr<Probe<3>> make_taylor_couette_probe(const TaylorCouetteParams&,
                                                             const CouetteCell&,
                                                             const TaylorCouetteStress&);

}  // namespace freshflow
