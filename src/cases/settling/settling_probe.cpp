// The settling probe (settling.hpp): the aggregate's centre over time, its settling speed and
// the wall-corrected Stokes theory.

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "cases/settling/settling.hpp"
#include "mixture/bounded_settling.hpp"

namespace freshflow {
namespace {

template <int D>
class SettlingProbe final : public Probe<D> {
 public:
  SettlingProbe(const SettlingParams& p, const SettlingPhases& m) : params_(p), phases_(m) {}

  void start(const StepView<D>& view) override {
    spacing_ = view.spacing;
    members_ = 0;
    for (auto b : view.particles.body) members_ += (b == 0);
    start_ = view.particles.bodies.at(0).centre;
    record(view);
  }

  void after_step(const StepView<D>& view) override { record(view); }

  std::vector<std::string> columns() const override {
    return {"ca_centre_height_m", "ca_settling_speed_m_s"};
  }
  std::vector<double> values() const override { return {height_.back(), speed_}; }

  void summarize(nlohmann::json& s) const override {
    const double v = settling_speed();
    s["ca_settling_velocity_m_s"] = v;
    s["ca_displacement_m"] = (end_ - start_).norm();
    s["ca_equivalent_diameter_m"] = equivalent_diameter();
    s["ca_elementary_particles"] = members_;
    s["ca_reynolds_number"] = phases_.mortar_density * std::abs(v) * equivalent_diameter() /
                              phases_.mortar_plastic_viscosity;
    s["ca_yield_number"] =
        phases_.mortar_yield_stress / ((phases_.aggregate_density - phases_.mortar_density) *
                                       phases_.gravity * equivalent_diameter());
    s["theory"]["ca_settling_velocity_m_s"] = theory_speed();
  }

  void save(io::ByteWriter& out) const override {
    out.put(spacing_), out.put(members_), out.put(times_), out.put(height_), out.put(speed_);
    for (int a = 0; a < 3; ++a) out.put(start_[a]), out.put(end_[a]);
  }
  void restore(io::ByteReader& in) override {
    in.get(spacing_), in.get(members_), in.get(times_), in.get(height_), in.get(speed_);
    for (int a = 0; a < 3; ++a) in.get(start_[a]), in.get(end_[a]);
  }

 private:
  void record(const StepView<D>& view) {
    const RigidBody& body = view.particles.bodies.at(0);
    times_.push_back(view.time);
    height_.push_back(body.centre[D - 1]);
    speed_ = -body.velocity[D - 1];
    end_ = body.centre;
  }

  /// The diameter of the disc (sphere) of the members' volume n l0^d: the lattice body's
  /// buoyant weight is that of this size exactly.
  double equivalent_diameter() const {
    const double volume = static_cast<double>(members_) * std::pow(spacing_, D);
    if constexpr (D == 2) return 2.0 * std::sqrt(volume / std::numbers::pi);
    return std::cbrt(6.0 * volume / std::numbers::pi);
  }

  double theory_speed() const {
    const double a = 0.5 * equivalent_diameter();
    const double drho = phases_.aggregate_density - phases_.mortar_density;
    const double mu = phases_.mortar_plastic_viscosity;
    const double wall = settling_wall_radius(params_, spacing_);
    if constexpr (D == 2)
      return mixture::cylinder_between_walls_speed(drho, a, wall, mu, phases_.gravity);
    return mixture::sphere_in_tube_speed(drho, a, wall, mu, phases_.gravity);
  }

  /// Mean downward speed over the last half (in time) of the path before the aggregate comes
  /// within one diameter of the floor (centre at 1.5 d), or of the run if it never does.
  double settling_speed() const {
    if (times_.size() < 2) return 0.0;
    std::size_t end = times_.size() - 1;
    for (std::size_t k = 0; k < times_.size(); ++k)
      if (height_[k] <= 1.5 * params_.aggregate_diameter) {
        end = k;
        break;
      }
    const double t_end = times_[end];
    if (!(t_end > times_.front())) return 0.0;
    const double t_mid = 0.5 * (times_.front() + t_end);
    std::size_t k = 0;
    while (times_[k + 1] < t_mid) ++k;
    const double f = (t_mid - times_[k]) / (times_[k + 1] - times_[k]);
    const double h_mid = height_[k] + f * (height_[k + 1] - height_[k]);
    return (h_mid - height_[end]) / (t_end - t_mid);
  }

  SettlingParams params_;
  SettlingPhases phases_;
  double spacing_ = 0.0;
  long members_ = 0;
  std::vector<double> times_, height_;
  double speed_ = 0.0;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero(), end_ = Eigen::Vector3d::Zero();
};

}  // namespace

template <int D>
std::unique_ptr<Probe<D>> make_settling_probe(const SettlingParams& p, const SettlingPhases& m) {
  return std::make_unique<SettlingProbe<D>>(p, m);
}

template std::unique_ptr<Probe<2>> make_settling_probe(const SettlingParams&,
                                                       const SettlingPhases&);
template std::unique_ptr<Probe<3>> make_settling_probe(const SettlingParams&,
                                                       const SettlingPhases&);

}  // namespace freshflow
