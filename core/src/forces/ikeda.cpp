#include "seaway/forces/ikeda.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include "seaway/error.h"

namespace seaway::forces {
namespace {

// Polynomial with coefficients from the highest power down to the constant (Horner).
double poly(double x, std::initializer_list<double> coefficients) {
  double y = 0.0;
  for (double c : coefficients)
    y = y * x + c;
  return y;
}

// Throws InputError unless value is finite and positive (or non-negative when allowZero).
void requirePositive(double value, const char* key, bool allowZero = false) {
  if (!std::isfinite(value) || value < 0.0 || (!allowZero && value == 0.0)) {
    std::ostringstream msg;
    msg << "must be " << (allowZero ? "non-negative" : "positive") << " and finite (got " << value
        << ")";
    throw InputError(msg.str(), "", 0, key);
  }
}

// Appends a warning when value lies outside [lo, hi] (the regression's range of [K]).
void checkRange(std::vector<std::string>& warnings, const char* name, double value, double lo,
                double hi) {
  if (value < lo || value > hi) {
    std::ostringstream msg;
    msg << name << " = " << value << " is outside the range " << lo << " .. " << hi
        << " of the Kawahara et al. (2011) regression";
    warnings.push_back(msg.str());
  }
}

// Frictional component at zero speed [K] (Kato's laminar skin friction, as used by Ikeda):
// r_f = d [(0.887 + 0.145 Cb)(1.7 + Cb B/d) - 2 OG/d] / pi, S_f = L (1.75 d + Cb B),
// C_f = 1.328 (3.22 r_f^2 phi_a^2 / (T nu))^(-1/2), B_F = (4 / (3 pi)) rho S_f r_f^3 phi_a
// omega C_f (dimensional, N m s / rad).
double frictionZeroSpeed(const IkedaInput& in) {
  const double bd = in.beam / in.draft;
  const double ogd = in.og / in.draft;
  const double rf = in.draft * ((0.887 + 0.145 * in.cb) * (1.7 + in.cb * bd) - 2.0 * ogd) / kPi;
  if (rf <= 0.0)
    return 0.0;
  const double sf = in.lpp * (1.75 * in.draft + in.cb * in.beam);
  const double period = 2.0 * kPi / in.omega;
  const double phi = in.rollAmplitude;
  const double cf = 1.328 / std::sqrt(3.22 * rf * rf * phi * phi / (period * in.nu));
  return 4.0 / (3.0 * kPi) * in.rho * sf * rf * rf * rf * phi * in.omega * cf;
}

// Wave component at zero speed, nondimensional [K] (the regression in X1 = B/d, X2 = Cb,
// X3 = Cm, X4 = 1 - OG/d, X5 = omega_hat, including the correction for a high centre of
// gravity): B_W_hat = A1 / X5 exp(-A2 (ln X5 - A3)^2 / 1.44).
double waveZeroSpeedHat(const IkedaInput& in, double omegaHat) {
  const double x1 = in.beam / in.draft;
  const double x2 = in.cb;
  const double x3 = in.cm;
  const double x4 = 1.0 - in.og / in.draft;
  const double x5 = omegaHat;

  // Amplitude A1 of the log-normal peak, with the high-KG factor AA1.
  const double a111 = poly(x1, {-0.002222, 0.040871, -0.286866, 0.599424});
  const double a112 = poly(x1, {0.010185, -0.161176, 0.904989, -1.641389});
  const double a113 = poly(x1, {-0.015422, 0.220371, -1.084987, 1.834167});
  const double a121 = poly(x1, {-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327});
  const double a122 = poly(x1, {0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778});
  const double a123 = poly(x1, {-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508});
  const double a124 = poly(x1, {0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992});
  const double a131 = poly(x1, {0.192207, -2.787462, 12.507855, -14.764856});
  const double a132 = poly(x1, {-0.350563, 5.222348, -23.974852, 29.007851});
  const double a133 = poly(x1, {0.237096, -3.535062, 16.368376, -20.539908});
  const double a134 = poly(x1, {-0.067119, 0.966362, -4.407535, 5.894703});
  const double a11 = poly(x2, {a111, a112, a113});
  const double a12 = poly(x2, {a121, a122, a123, a124});
  const double a13 = poly(x2, {a131, a132, a133, a134});
  const double aa111 = poly(x1, {17.945, -166.294, 489.799, -493.142});
  const double aa112 = poly(x1, {-25.507, 236.275, -698.683, 701.494});
  const double aa113 = poly(x1, {9.077, -84.332, 249.983, -250.787});
  const double aa121 = poly(x1, {-16.872, 156.399, -460.689, 463.848});
  const double aa122 = poly(x1, {24.015, -222.507, 658.027, -660.665});
  const double aa123 = poly(x1, {-8.56, 79.549, -235.827, 236.579});
  const double aa11 = poly(x2, {aa111, aa112, aa113});
  const double aa12 = poly(x2, {aa121, aa122, aa123});
  const double aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;
  const double a1 = poly(x4, {a11, a12, a13}) * aa1;

  // Width A2 of the peak.
  const double a2 = poly(x4, {-1.402, 7.189, -10.993, 9.45});

  // Position A3 of the peak in ln(omega_hat), with the high-KG correction AA3.
  const double a31 =
      poly(x2, {-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827});
  const double a32 = poly(x2, {61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917,
                               -43358.7938, 4714.7918});
  const double a33 = poly(x2, {-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392,
                               95501.4948, -10682.8619});
  const double a34 = poly(x2, {-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189,
                               58039.7328, -4774.6414});
  const double a35 = poly(x2, {709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259,
                               -457313.6939, 46600.823});
  const double a36 = poly(x2, {-822735.9289, 3238899.7308, -5256636.5472, 4500543.147,
                               -2143487.3508, 538548.1194, -55751.1528});
  const double a37 = poly(x2, {299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393,
                               -196679.7143, 20467.0904});
  const double aa311 = poly(x2, {-17.102, 41.495, -33.234, 8.8007}) * x4 +
                       poly(x2, {36.566, -89.203, 71.8, -18.108});
  const double aa31 = poly(x1, {-0.3767, 3.39, -10.356, 11.588}) * aa311;
  const double aa32 = poly(x1, {-0.0727, 0.7, -1.2818});
  const double xx4 = x4 - aa32;
  const double aa3 = aa31 * (poly(xx4, {-1.05584, 12.688, -63.70534, 172.84571, -274.05701,
                                        257.68705, -141.40915, 44.13177, -7.1654, 0.0}) +
                             poly(x1, {-0.0495, 0.4518, -0.61655}));
  const double a3 = poly(x4, {a31, a32, a33, a34, a35, a36, a37}) + aa3;

  const double lnx = std::log(x5) - a3;
  return a1 / x5 * std::exp(-a2 * lnx * lnx / 1.44);
}

// Eddy component at zero speed, nondimensional [K]:
// B_E_hat = 4 omega_hat phi_a / (3 pi Cb (B/d)^3) C_R, C_R = A_E exp(B_E1 + B_E2 Cm^B_E3).
double eddyZeroSpeedHat(const IkedaInput& in, double omegaHat) {
  const double cb = in.cb;
  const double bd = in.beam / in.draft;
  const double ogd = in.og / in.draft;
  const double fe1 = (-0.0182 * cb + 0.0155) * std::pow(bd - 1.8, 3);
  const double fe2 = poly(cb, {-79.414, 215.695, -215.883, 93.894, -14.848});
  const double ae = fe1 + fe2;
  const double be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd *
                     ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
  const double be2 = (0.25 * ogd + 0.95) * ogd + poly(cb, {-219.2, 443.7, -283.3, 59.6});
  const double be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
  const double cr = ae * std::exp(be1 + be2 * std::pow(in.cm, be3));
  return 4.0 * omegaHat * in.rollAmplitude / (3.0 * kPi * cb * bd * bd * bd) * cr;
}

// Bilge-keel component at zero speed, nondimensional [K] (phi_a in degrees in this regression):
// B_BK_hat = A_BK exp(B_BK1 + B_BK2 Cm^B_BK3) omega_hat.
double bilgeKeelHat(const IkedaInput& in, double omegaHat) {
  const double cb = in.cb;
  const double bd = in.beam / in.draft;
  const double ogd = in.og / in.draft;
  const double lbkl = in.bilgeKeelLength / in.lpp;
  const double bbkb = in.bilgeKeelBreadth / in.beam;
  const double phiDeg = rad2deg(in.rollAmplitude);
  const double fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) * (bd - 2.83) - 2.21 * cb + 2.632;
  const double fbk2 = poly(phiDeg, {0.00255, 0.122, 0.4794});
  const double fbk3 = (-0.8913 * bbkb * bbkb - 0.0733 * bbkb) * lbkl * lbkl +
                      (5.2857 * bbkb * bbkb - 0.01185 * bbkb + 0.00189) * lbkl;
  const double abk = fbk1 * fbk2 * fbk3;
  const double bbk1 =
      (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phiDeg * phiDeg - 0.0425 * phiDeg - 1.86) *
      ogd;
  const double bbk2 =
      -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
  const double bbk3 = 2.5 * ogd + 15.75;
  return abk * std::exp(bbk1 + bbk2 * std::pow(in.cm, bbk3)) * omegaHat;
}

// Speed factor of the wave component [H, I]: with Omega = U omega / g and zeta_d = omega^2 d / g,
// B_W / B_W0 = 0.5 [A2 + 1 + (A2 - 1) tanh(20 (Omega - 0.3)) + (2 A1 - A2 - 1)
// exp(-150 (Omega - 0.25)^2)], A1 = 1 + zeta_d^-1.2 exp(-2 zeta_d), A2 = 0.5 + zeta_d^-1
// exp(-2 zeta_d).
double waveSpeedFactor(const IkedaInput& in) {
  if (in.speed == 0.0)
    return 1.0;
  const double bigOmega = in.speed * in.omega / in.g;
  const double zetaD = in.omega * in.omega * in.draft / in.g;
  const double decay = std::exp(-2.0 * zetaD);
  const double a1 = 1.0 + std::pow(zetaD, -1.2) * decay;
  const double a2 = 0.5 + decay / zetaD;
  const double dOmega = bigOmega - 0.25;
  return 0.5 * (a2 + 1.0 + (a2 - 1.0) * std::tanh(20.0 * (bigOmega - 0.3)) +
                (2.0 * a1 - a2 - 1.0) * std::exp(-150.0 * dOmega * dOmega));
}

// Speed factor of the eddy component [H, I]: (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U.
double eddySpeedFactor(const IkedaInput& in) {
  if (in.speed == 0.0)
    return 1.0;
  const double k = 0.04 * in.omega * in.lpp / in.speed;
  return k * k / (1.0 + k * k);
}

// Hull lift damping [H, I], dimensional (N m s / rad): B_L = (rho/2) S U k_N l_o l_R
// [1 - 1.4 OG/l_R + 0.7 OG^2 / (l_o l_R)] with S = L d, l_o = 0.3 d, l_R = 0.5 d,
// k_N = 2 pi d / L + kappa (4.1 B / L - 0.045), kappa = 0 (Cm <= 0.92), 0.1 (0.92 < Cm <=
// 0.97), 0.3 (Cm > 0.97). OG is positive downward here too: the bracket is smallest when
// the roll axis lies at the depth l_o of the lift force.
double hullLift(const IkedaInput& in) {
  if (in.speed == 0.0)
    return 0.0;
  const double kappa = in.cm <= 0.92 ? 0.0 : (in.cm <= 0.97 ? 0.1 : 0.3);
  const double kn = 2.0 * kPi * in.draft / in.lpp + kappa * (4.1 * in.beam / in.lpp - 0.045);
  const double lo = 0.3 * in.draft;
  const double lr = 0.5 * in.draft;
  const double og = in.og;
  return 0.5 * in.rho * in.lpp * in.draft * in.speed * kn * lo * lr *
         (1.0 - 1.4 * og / lr + 0.7 * og * og / (lo * lr));
}

}  // namespace

namespace {

// Lewis coefficients a1, a3 of a section of half-breadth to draft ratio h0 and area
// coefficient sigma (Lewis 1929; the closed form as in Journee & Adegeest 2003): sigma within
// the Lewis range is kept, outside it is moved to the nearest conformal form.
std::pair<double, double> lewisCoefficients(double h0, double sigma) {
  const double q = (h0 - 1.0) / (h0 + 1.0);
  // The conformal mapping exists for 9 - 2 C1 >= 0 and a3 > -1.
  double c1 = (3.0 + 4.0 * sigma / kPi) + (1.0 - 4.0 * sigma / kPi) * q * q;
  c1 = std::min(c1, 4.5);
  double a3 = (-c1 + 3.0 + std::sqrt(9.0 - 2.0 * c1)) / c1;
  a3 = std::max(a3, -0.99);
  const double a1 = (1.0 + a3) * q;
  return {a1, a3};
}

// Ikeda's bilge radius of a section from its H0 and sigma (the square-bilge form of equal
// area), limited to the draft and the half-breadth.
double bilgeRadiusEstimate(double beam, double draft, double sigma) {
  const double h0 = beam / (2.0 * draft);
  const double s = std::min(sigma, 0.999);
  const double r = 2.0 * draft * std::sqrt(std::max(0.0, h0 * (s - 1.0) / (kPi - 4.0)));
  return std::min({r, draft, 0.5 * beam});
}

// Ikeda's eddy-making coefficient C_R of one section at zero speed [I, eq. 2.3.x]: og is the
// depth of the roll axis below the waterline (positive downward), rb the bilge radius.
double eddyCoefficient(const IkedaSection& sec, double og, double rb) {
  const double d = sec.draft;
  const double h0 = sec.beam / (2.0 * d);
  const double sigma = std::clamp(sec.area / (sec.beam * d), 0.05, 0.999);
  // Named copies, not a structured binding: the lambda below captures them (clang 14 cannot
  // capture a binding).
  const auto lewis = lewisCoefficients(h0, sigma);
  const double a1 = lewis.first, a3 = lewis.second;
  const double m = 0.5 * sec.beam / (1.0 + a1 + a3);
  auto rmax = [&](double psi) {
    const double u = (1.0 + a1) * std::sin(psi) - a3 * std::sin(3.0 * psi);
    const double v = (1.0 - a1) * std::cos(psi) + a3 * std::cos(3.0 * psi);
    return m * std::sqrt(u * u + v * v);
  };
  // The angle of the largest radius: psi = 0 or psi2 = arccos(a1 (1 + a3) / (4 a3)) / 2.
  double psi = 0.0;
  if (a3 != 0.0) {
    const double c = a1 * (1.0 + a3) / (4.0 * a3);
    if (std::abs(c) <= 1.0) {
      const double psi2 = 0.5 * std::acos(c);
      if (rmax(psi2) > rmax(0.0))
        psi = psi2;
    }
  }
  const double r = rmax(psi);
  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double sp = std::sin(kPi * sigma);
  const double f2 =
      0.5 * (1.0 - std::cos(kPi * sigma)) - 1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * sp * sp;
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  const double below = d - og;  // the section's depth below the roll axis
  if (!(below > 0.0))
    return 0.0;
  const double h0p = h0 * d / below;
  const double sigmap = std::max((sigma * d - og) / below, 1e-3);
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 +
                   2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double ca = (6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1;
  const double cb = (6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1;
  const double bigA =
      -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) + ca * std::cos(psi);
  const double bigB =
      -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) + cb * std::sin(psi);
  // Maximum velocity on the section over r_max times the roll rate, and the parameter gamma.
  const double vmax = f3 * (r + 2.0 * m / h * std::hypot(bigA, bigB));
  const double gamma = std::sqrt(kPi) * vmax / (2.0 * below * std::sqrt(h0p * sigmap));
  const double cp = 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);
  const double fr = f1 * rb / d;
  return (r / d) * (r / d) * cp * ((1.0 - fr) * (1.0 - og / d - fr) + f2 * (h0 - fr) * (h0 - fr));
}

// The bilge keels' damping per unit length [I]: normal force on the keel and the pressure it
// creates on the hull, at a section of draft d, H0, sigma and bilge radius rb (N m s / rad / m).
double bilgeKeelPerLength(const IkedaInput& in, double d, double h0, double sigma, double rb) {
  const double b = in.bilgeKeelBreadth;
  const double phi = in.rollAmplitude;
  const double og = in.og;
  const double k = 1.0 - std::sqrt(2.0) / 2.0;
  // Distance from the roll axis to the bilge keel (at 45 deg on the bilge circle).
  const double rbk = d * std::hypot(h0 - k * rb / d, 1.0 - og / d - k * rb / d);
  const double f = 1.0 + 0.3 * std::exp(-160.0 * (1.0 - sigma));
  const double kc = kPi * rbk * phi * f / b;  // Keulegan-Carpenter number of the keel
  const double cd = 22.5 / kc + 2.4;
  const double normal =
      4.0 / (3.0 * kPi) * in.rho * rbk * rbk * rbk * b * in.omega * phi * f * f * cd;
  // Hull pressure: negative behind the keel over the length S0 along the girth, positive
  // ahead of it [I].
  const double s0 = 0.3 * kPi * f * rbk * phi + 1.95 * b;
  const double m1 = rb / d, m2 = og / d, m3 = 1.0 - m1 - m2, m4 = h0 - m1;
  const double den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
  const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
  const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
  double m7 = 0.0, m8 = 0.0;
  if (s0 > 0.25 * kPi * rb) {
    m7 = s0 / d - 0.25 * kPi * m1;
    m8 = m7 + 0.414 * m1;
  } else {
    m8 = rb > 0.0 ? 1.414 * m1 * (1.0 - std::cos(s0 / rb)) : 0.0;
  }
  const double a0 = (m3 + m4) * m8 - m7 * m7;
  const double b0 = m4 * m4 / (3.0 * (h0 - 0.215 * m1)) +
                    (1.0 - m1) * (1.0 - m1) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) +
                    m1 * (m3 * m5 + m4 * m6);
  const double cpMinus = -22.5 / kc - 1.2;
  const double cpPlus = 1.2;
  const double hull = 4.0 / (3.0 * kPi) * in.rho * rbk * rbk * d * d * in.omega * phi * f * f *
                      (-a0 * cpMinus + b0 * cpPlus);
  return normal + std::max(hull, 0.0);
}

}  // namespace

double eddyMakingCoefficient(const IkedaSection& section, double og, double bilgeRadius) {
  requirePositive(section.beam, "beam");
  requirePositive(section.draft, "draft");
  requirePositive(section.area, "area");
  const double sigma = std::clamp(section.area / (section.beam * section.draft), 0.05, 0.999);
  const double rb =
      bilgeRadius > 0.0 ? bilgeRadius : bilgeRadiusEstimate(section.beam, section.draft, sigma);
  return eddyCoefficient(section, og, rb);
}

IkedaResult ikedaOriginal(const IkedaOriginalInput& oi) {
  const IkedaInput& in = oi.ship;
  // The simplified estimate validates the particulars and gives the scale, the lift, the
  // speed factors and the wave regression.
  IkedaResult r = ikedaRollDamping(in);
  if (oi.sections.size() < 3)
    throw InputError("Ikeda's original method needs at least three wetted sections", "", 0,
                     "sections");
  requirePositive(oi.wettedArea, "wettedArea", true);
  requirePositive(oi.bilgeRadius, "bilgeRadius", true);
  // Friction (Kato, with the turbulent term) [I].
  const double sf =
      oi.wettedArea > 0.0 ? oi.wettedArea : in.lpp * (1.7 * in.draft + in.cb * in.beam);
  const double rf = ((0.887 + 0.145 * in.cb) * sf / in.lpp - 2.0 * in.og) / kPi;
  double friction = 0.0;
  if (rf > 0.0) {
    const double rn = 0.512 * std::pow(rf * in.rollAmplitude, 2) * in.omega / in.nu;
    const double cf = 1.328 / std::sqrt(rn) + 0.014 * std::pow(rn, -0.114);
    friction = 4.0 / (3.0 * kPi) * in.rho * sf * rf * rf * rf * in.rollAmplitude * in.omega * cf *
               (1.0 + 4.1 * in.speed / (in.omega * in.lpp));
  }
  // Eddy making, section by section (trapezoidal rule along x).
  auto sectionEddy = [&](const IkedaSection& sec) {
    if (!(sec.draft > 0.0) || !(sec.beam > 0.0) || !(sec.area > 0.0))
      return 0.0;
    const double sigma = std::clamp(sec.area / (sec.beam * sec.draft), 0.05, 0.999);
    const double rb =
        oi.bilgeRadius > 0.0 ? oi.bilgeRadius : bilgeRadiusEstimate(sec.beam, sec.draft, sigma);
    return 4.0 / (3.0 * kPi) * in.rho * std::pow(sec.draft, 4) * in.omega * in.rollAmplitude *
           eddyCoefficient(sec, in.og, rb);
  };
  double eddy = 0.0;
  for (std::size_t i = 0; i + 1 < oi.sections.size(); ++i) {
    const double dx = oi.sections[i + 1].x - oi.sections[i].x;
    eddy += 0.5 * dx * (sectionEddy(oi.sections[i]) + sectionEddy(oi.sections[i + 1]));
  }
  eddy *= eddySpeedFactor(in);
  // Bilge keels at the section nearest their middle.
  double bilgeKeel = 0.0;
  if (in.bilgeKeelLength > 0.0 && in.bilgeKeelBreadth > 0.0) {
    const IkedaSection* at = &oi.sections.front();
    for (const IkedaSection& sec : oi.sections)
      if (std::abs(sec.x - oi.bilgeKeelX) < std::abs(at->x - oi.bilgeKeelX))
        at = &sec;
    if (at->draft > 0.0 && at->beam > 0.0 && at->area > 0.0) {
      const double sigma = std::clamp(at->area / (at->beam * at->draft), 0.05, 0.999);
      const double rb =
          oi.bilgeRadius > 0.0 ? oi.bilgeRadius : bilgeRadiusEstimate(at->beam, at->draft, sigma);
      bilgeKeel = in.bilgeKeelLength *
                  bilgeKeelPerLength(in, at->draft, at->beam / (2.0 * at->draft), sigma, rb);
    }
  }
  r.friction = friction / r.scale;
  r.eddy = eddy / r.scale;
  r.bilgeKeel = bilgeKeel / r.scale;
  if (oi.waveDamping)
    r.wave = std::max(*oi.waveDamping, 0.0) * waveSpeedFactor(in) / r.scale;
  r.total = r.friction + r.wave + r.eddy + r.bilgeKeel + r.lift;
  r.b44 = r.total * r.scale;
  return r;
}

IkedaResult ikedaRollDamping(const IkedaInput& in) {
  // Validate the particulars (bad values are user input).
  requirePositive(in.lpp, "lpp");
  requirePositive(in.beam, "beam");
  requirePositive(in.draft, "draft");
  requirePositive(in.cb, "cb");
  requirePositive(in.cm, "cm");
  requirePositive(in.rollAmplitude, "rollAmplitude");
  requirePositive(in.omega, "omega");
  requirePositive(in.rho, "rho");
  requirePositive(in.g, "g");
  requirePositive(in.nu, "nu");
  requirePositive(in.speed, "speed", true);
  requirePositive(in.bilgeKeelLength, "bilgeKeelLength", true);
  requirePositive(in.bilgeKeelBreadth, "bilgeKeelBreadth", true);
  requirePositive(in.volume, "volume", true);
  if (!std::isfinite(in.og))
    throw InputError("must be finite", "", 0, "og");

  IkedaResult r;
  const double formVolume = in.cb * in.lpp * in.beam * in.draft;
  const double volume = in.volume > 0.0 ? in.volume : formVolume;
  r.omegaHat = in.omega * std::sqrt(in.beam / (2.0 * in.g));
  r.scale = in.rho * volume * in.beam * in.beam * std::sqrt(2.0 * in.g / in.beam);

  // Warn outside the ranges of the regression [K].
  const bool hasBilgeKeels = in.bilgeKeelLength > 0.0 && in.bilgeKeelBreadth > 0.0;
  checkRange(r.warnings, "Cb", in.cb, 0.5, 0.85);
  checkRange(r.warnings, "B/d", in.beam / in.draft, 2.5, 4.5);
  checkRange(r.warnings, "OG/d", in.og / in.draft, -1.5, 0.2);
  checkRange(r.warnings, "Cm", in.cm, 0.9, 0.99);
  checkRange(r.warnings, "omega_hat", r.omegaHat, 0.0, 1.0);
  if (hasBilgeKeels) {
    checkRange(r.warnings, "bBK/B", in.bilgeKeelBreadth / in.beam, 0.01, 0.06);
    checkRange(r.warnings, "lBK/Lpp", in.bilgeKeelLength / in.lpp, 0.05, 0.4);
  } else if (in.bilgeKeelLength > 0.0 || in.bilgeKeelBreadth > 0.0) {
    r.warnings.emplace_back(
        "bilge keel needs both a length and a breadth; the bilge-keel component is left out");
  }
  if (in.volume > 0.0 && std::abs(in.volume - formVolume) > 0.02 * formVolume) {
    std::ostringstream msg;
    msg << "volume " << in.volume << " m3 differs from Cb Lpp B d = " << formVolume
        << " m3 by more than 2 %";
    r.warnings.push_back(msg.str());
  }

  // Friction: zero-speed value [K] times Ikeda's speed factor 1 + 4.1 U / (omega L) [H].
  const double frictionFactor = 1.0 + 4.1 * in.speed / (in.omega * in.lpp);
  r.friction = frictionZeroSpeed(in) * frictionFactor / r.scale;

  // Wave, eddy and bilge-keel components [K], wave and eddy with their speed factors [H].
  r.wave = waveZeroSpeedHat(in, r.omegaHat) * waveSpeedFactor(in);
  r.eddy = eddyZeroSpeedHat(in, r.omegaHat) * eddySpeedFactor(in);
  r.bilgeKeel = hasBilgeKeels ? bilgeKeelHat(in, r.omegaHat) : 0.0;

  // Hull lift [H], nondimensionalised like the others.
  r.lift = hullLift(in) / r.scale;

  // Outside their ranges the regressions can turn negative (the eddy term of a box, Cb = Cm =
  // 1, does): a damping component is never negative, so it is set to zero, with a warning.
  for (auto [value, name] : {std::pair<double*, const char*>{&r.wave, "wave"},
                             {&r.eddy, "eddy"},
                             {&r.bilgeKeel, "bilge-keel"}}) {
    if (*value < 0.0) {
      r.warnings.push_back(std::string("the ") + name +
                           " regression gives a negative component here (set to zero); "
                           "Ikeda's original method (method: original) uses the sections");
      *value = 0.0;
    }
  }

  r.total = r.friction + r.wave + r.eddy + r.bilgeKeel + r.lift;
  r.b44 = r.total * r.scale;
  return r;
}

LinearQuadraticDamping splitEquivalentDamping(double omega, double amplitude1, double bEq1,
                                              double amplitude2, double bEq2) {
  requirePositive(omega, "omega");
  requirePositive(amplitude1, "amplitude1");
  requirePositive(amplitude2, "amplitude2");
  if (amplitude1 == amplitude2) {
    throw InputError("the two amplitudes must differ", "", 0, "amplitude2");
  }
  // Two equations B_eq,i = B1 + c phi_i B2 with c = 8 omega / (3 pi).
  const double c = 8.0 * omega / (3.0 * kPi);
  LinearQuadraticDamping d;
  d.b2 = (bEq2 - bEq1) / (c * (amplitude2 - amplitude1));
  d.b1 = bEq1 - c * amplitude1 * d.b2;
  return d;
}

LinearQuadraticDamping componentSplit(const IkedaResult& r, double omega, double amplitude,
                                      bool withWave) {
  requirePositive(omega, "omega");
  requirePositive(amplitude, "amplitude");
  LinearQuadraticDamping d;
  d.b1 = (r.friction + r.lift + (withWave ? r.wave : 0.0)) * r.scale;
  d.b2 = (r.eddy + r.bilgeKeel) * r.scale / (8.0 / (3.0 * kPi) * omega * amplitude);
  return d;
}

double criticalDampingRatio(double b44, double inertia, double stiffness) {
  requirePositive(inertia, "inertia");
  requirePositive(stiffness, "stiffness");
  return b44 / (2.0 * std::sqrt(inertia * stiffness));
}

}  // namespace seaway::forces
