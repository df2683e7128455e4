#pragma once
// The exact solution of the Riemann problem for the ideal gas (gamma-law, P = (gamma - 1) rho e),
// after E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.
// (Springer 2009), chapter 4: the star pressure p* is the root of the pressure function
// f(p) = f_L(p) + f_R(p) + (u_R - u_L) (eqs. 4.5-4.8), found by Newton iteration from the
// adaptive initial guess of section 4.3.2 (PVRS, two-rarefaction or two-shock, eqs. 4.46-4.48);
// u* follows from eq. 4.9 and the self-similar solution at xi = (x - x0)/t is sampled as in
// section 4.5 (Fig. 4.14). It is the reference for the Sod shock tube (`ejecta verify sod`).
//
// States that would create a vacuum (Toro eq. 4.40 fails: 2(a_L + a_R)/(gamma - 1) <= u_R - u_L)
// are refused: the verification problems never produce one.
namespace ejecta::core::verification {

struct GasState {
  double rho = 0.0, u = 0.0, p = 0.0;  // density, velocity along the tube, pressure
};

// One of the two non-linear waves. A shock has head == tail == its speed; a rarefaction fan
// runs from its head (next to the undisturbed state) to its tail (next to the star region).
struct Wave {
  bool shock = false;
  double head = 0.0, tail = 0.0;  // speeds dx/dt
};

class ExactRiemann {
 public:
  // Throws sdk::InputError for a non-positive density or pressure, gamma <= 1, or states that
  // would create a vacuum; sdk::RuntimeError if the Newton iteration does not converge.
  ExactRiemann(GasState left, GasState right, double gamma);

  // The solution at xi = (x - x0) / t (x0: the initial interface).
  GasState sample(double xi) const;

  double star_pressure() const { return p_star_; }
  double star_velocity() const { return u_star_; }  // also the contact speed
  double star_density_left() const { return rho_star_l_; }
  double star_density_right() const { return rho_star_r_; }
  const Wave& left_wave() const { return left_wave_; }
  const Wave& right_wave() const { return right_wave_; }
  double gamma() const { return gamma_; }
  int iterations() const { return iterations_; }  // Newton steps taken

 private:
  GasState l_, r_;
  double gamma_;
  double a_l_, a_r_;  // sound speeds of the initial states
  double p_star_ = 0.0, u_star_ = 0.0, rho_star_l_ = 0.0, rho_star_r_ = 0.0;
  Wave left_wave_, right_wave_;
  int iterations_ = 0;
};

}  // namespace ejecta::core::verification
