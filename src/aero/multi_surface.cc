#include "aerobat/aero/multi_surface.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "aerobat/error.h"
#include "aerobat/math/scalar.h"
#include "solver_tolerances.h"

namespace aerobat::aero {

namespace {

constexpr double kInvFourPi = 1.0 / (4.0 * math::kPi);
/// Core of a surface's induction on itself, as a fraction of its span: a 0/0 guard only (it changes
/// the velocity at the nearest control point, >= 1e-4 spans from a leg at 80 stations, by < 1e-8).
constexpr double kSelfCoreFraction = 1e-8;
/// Core of a surface's induction on another, as a fraction of the inducing node's spacing (legs) or the
/// inducing segment's width (bound segments): docs/lifting-line.md, section 9.
constexpr double kCrossCoreFraction = 0.1;

/// Normal velocity (along zeta, the side lift points to) at a point of the plate's plane from a
/// straight unit vortex from A to B in that plane, Scully core r_c: the Biot-Savart segment law with
/// |r1 x r2|^2 regularised by r_c^2 |r0|^2. In-plane segments induce no in-plane velocity in the plane.
inline double bound_zeta(double p_xi, double p_eta, double a_xi, double a_eta, double b_xi, double b_eta,
                         double core) {
  const double r1x = p_xi - a_xi, r1y = p_eta - a_eta;
  const double r2x = p_xi - b_xi, r2y = p_eta - b_eta;
  const double r0x = b_xi - a_xi, r0y = b_eta - a_eta;
  const double cross = r1x * r2y - r1y * r2x;
  const double r1 = std::sqrt(r1x * r1x + r1y * r1y), r2 = std::sqrt(r2x * r2x + r2y * r2y);
  const double denominator = cross * cross + core * core * (r0x * r0x + r0y * r0y);
  if (!(denominator > 0.0) || r1 == 0.0 || r2 == 0.0) return 0.0;
  return kInvFourPi * cross / denominator * ((r0x * r1x + r0y * r1y) / r1 - (r0x * r2x + r0y * r2y) / r2);
}

/// Velocity (xi, zeta) at P from a semi-infinite unit vortex starting at node N and directed along
/// u = (cos a, 0, sin a), Scully core r_c. With r = P - N = (dxi, deta, dzeta):
/// v = (u x r) / (|u x r|^2 + r_c^2) (1 + u.r / |r|) / (4 pi).
inline void leg_velocity(double dxi, double deta, double dzeta, double cos_a, double sin_a, double core,
                         double* v_xi, double* v_zeta) {
  const double cx = -sin_a * deta;                   // (u x r)_xi
  const double cy = sin_a * dxi - cos_a * dzeta;     // (u x r)_eta
  const double cz = cos_a * deta;                    // (u x r)_zeta
  const double r = std::sqrt(dxi * dxi + deta * deta + dzeta * dzeta);
  const double h2 = cx * cx + cy * cy + cz * cz + core * core;
  if (!(h2 > 0.0) || r == 0.0) {
    *v_xi = *v_zeta = 0.0;
    return;
  }
  const double f = kInvFourPi * (1.0 + (cos_a * dxi + sin_a * dzeta) / r) / h2;
  *v_xi = f * cx;
  *v_zeta = f * cz;
}

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

MultiSurfaceLiftingLine::MultiSurfaceLiftingLine(const geometry::Plate& plate, int n, const SectionLaw& law,
                                                 NewtonOptions options)
    : law_(law), options_(options) {
  options_.validate();
  AEROBAT_ASSERT(n >= 2, "need at least 2 stations per surface, got " << n);
  AEROBAT_ASSERT(!plate.surfaces.empty(), "a plate without surfaces");
  const int K = static_cast<int>(plate.surfaces.size());
  const int N = K * n;
  stations_.span_m = plate.span_m();
  stations_.area_m2 = plate.area_m2();
  stations_.theta_rad.resize(N);
  stations_.s_m.resize(N);
  stations_.chord_m.resize(N);
  stations_.weight_m.resize(N);
  stations_.surface_index.resize(N);
  x_qc_.resize(N);
  cp_xi_.resize(N);
  cp_eta_.resize(N);
  cp_surface_.resize(N);
  node_xi_.resize(K * (n + 1));
  node_eta_.resize(K * (n + 1));
  node_core_.resize(K * (n + 1));
  node_surface_.resize(K * (n + 1));
  self_core_.resize(K);
  std::vector<std::vector<double>> node_s(K);
  for (int k = 0; k < K; ++k) {
    const geometry::Surface& surface = plate.surfaces[k];
    SurfaceGrid grid;
    grid.begin = k * n;
    grid.n = n;
    grid.node_begin = k * (n + 1);
    grid.centre_m = 0.5 * (surface.span_min_m() + surface.span_max_m());
    grid.span_m = surface.span_max_m() - surface.span_min_m();
    grid.area_m2 = surface.area_m2();
    self_core_[k] = kSelfCoreFraction * grid.span_m;
    auto x_qc = [&](double s) { return surface.x_le_at(s) - 0.25 * surface.chord_at(s); };
    std::vector<double>& s_nodes = node_s[k];
    s_nodes.resize(n + 1);
    for (int j = 0; j <= n; ++j) {
      s_nodes[j] = grid.centre_m - 0.5 * grid.span_m * std::cos(j * math::kPi / n);
    }
    s_nodes.front() = surface.span_min_m();
    s_nodes.back() = surface.span_max_m();
    for (int j = 0; j <= n; ++j) {
      const int node = grid.node_begin + j;
      node_xi_[node] = -x_qc(s_nodes[j]);  // xi = -x_B: downstream along the chord
      node_eta_[node] = s_nodes[j];
      const double left = s_nodes[std::max(j - 1, 0)], right = s_nodes[std::min(j + 1, n)];
      node_core_[node] = kCrossCoreFraction * (right - left) / (j == 0 || j == n ? 1.0 : 2.0);
      node_surface_[node] = k;
    }
    for (int i = 0; i < n; ++i) {
      const int g = grid.begin + i;
      const int a = grid.node_begin + i, b = a + 1;
      cp_xi_[g] = 0.5 * (node_xi_[a] + node_xi_[b]);  // on the bound segment
      cp_eta_[g] = 0.5 * (node_eta_[a] + node_eta_[b]);
      cp_surface_[g] = k;
      stations_.s_m[g] = cp_eta_[g];
      stations_.chord_m[g] = surface.chord_at(cp_eta_[g]);
      stations_.weight_m[g] = node_eta_[b] - node_eta_[a];
      stations_.theta_rad[g] = std::acos(std::clamp((grid.centre_m - cp_eta_[g]) / (0.5 * grid.span_m), -1.0, 1.0));
      stations_.surface_index[g] = k;
      x_qc_[g] = -cp_xi_[g];
    }
    surfaces_.push_back(grid);
  }
  mean_chord_m_ = stations_.area_m2 / stations_.span_m;
  // Squared core of every node as seen from a control point of each surface: the self core on its own
  // surface, the cross core elsewhere.
  const int nodes = static_cast<int>(node_xi_.size());
  node_core2_.resize(K * nodes);
  for (int receiving = 0; receiving < K; ++receiving) {
    for (int node = 0; node < nodes; ++node) {
      const double core = node_surface_[node] == receiving ? self_core_[node_surface_[node]] : node_core_[node];
      node_core2_[receiving * nodes + node] = core * core;
    }
  }

  // Bound segments lie in the plate's plane and induce only normal velocity there, whatever alpha.
  bound_normal_.resize(N, N);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const int k = cp_surface_[j];
      const int a = surfaces_[k].node_begin + (j - surfaces_[k].begin), b = a + 1;
      // A control point on its own (straight) bound segment: the principal value is zero.
      if (i == j) {
        bound_normal_(i, j) = 0.0;
        continue;
      }
      const double core = k == cp_surface_[i] ? self_core_[k] : kCrossCoreFraction * stations_.weight_m[j];
      // w = -v_zeta: the downwash takes the normal velocity off.
      bound_normal_(i, j) =
          -bound_zeta(cp_xi_[i], cp_eta_[i], node_xi_[a], node_eta_[a], node_xi_[b], node_eta_[b], core);
    }
  }

  // Mirror symmetry about the plate's span centre: surface k' mirrors k when its nodes are k's reflected
  // (same x, s -> 2 s_c - s). Station i of k then mirrors station n-1-i of k'.
  const double centre = 0.5 * (plate.span_min_m() + plate.span_max_m());
  std::vector<int> mirror(N, -1);
  mirror_surface_.assign(K, -1);
  bool symmetric = options_.use_symmetry;
  for (int k = 0; symmetric && k < K; ++k) {
    int partner = -1;
    for (int m = 0; m < K && partner < 0; ++m) {
      bool same = true;
      for (int j = 0; same && j <= n; ++j) {
        const int a = surfaces_[k].node_begin + j, b = surfaces_[m].node_begin + (n - j);
        const double tol = tolerances::kMirror * std::max(1.0, stations_.span_m);
        same = std::abs(node_eta_[a] + node_eta_[b] - 2.0 * centre) <= tol &&
               std::abs(node_xi_[a] - node_xi_[b]) <= tol;
      }
      for (int i = 0; same && i < n; ++i) {
        const double c = stations_.chord_m[surfaces_[k].begin + i];
        same = std::abs(c - stations_.chord_m[surfaces_[m].begin + (n - 1 - i)]) <=
               tolerances::kMirror * std::max(1.0, c);
      }
      if (same) partner = m;
    }
    if (partner < 0) symmetric = false;
    mirror_surface_[k] = partner;
    for (int i = 0; symmetric && i < n; ++i) mirror[surfaces_[k].begin + i] = surfaces_[partner].begin + (n - 1 - i);
  }
  unknown_of_.assign(N, -1);
  rep_rows_.clear();
  for (int i = 0; i < N; ++i) {
    if (symmetric && mirror[i] < i) {
      unknown_of_[i] = unknown_of_[mirror[i]];
      continue;
    }
    unknown_of_[i] = static_cast<int>(rep_rows_.size());
    rep_rows_.push_back(i);
  }
  unknowns_ = static_cast<int>(rep_rows_.size());
  if (!symmetric) mirror_surface_.assign(K, -1);
}

void MultiSurfaceLiftingLine::reduced_influence(double alpha_rad, Eigen::MatrixXd& Wn, Eigen::MatrixXd& Wt) const {
  Eigen::MatrixXd full_n, full_t;
  influence_rows(alpha_rad, rep_rows_, full_n, full_t);
  Wn = Eigen::MatrixXd::Zero(unknowns_, unknowns_);
  Wt = Eigen::MatrixXd::Zero(unknowns_, unknowns_);
  for (int j = 0; j < stations_.size(); ++j) {
    Wn.col(unknown_of_[j]) += full_n.col(j);
    Wt.col(unknown_of_[j]) += full_t.col(j);
  }
}

void MultiSurfaceLiftingLine::influence_rows(double alpha_rad, const std::vector<int>& rows, Eigen::MatrixXd& normal,
                                             Eigen::MatrixXd& tangential) const {
  const int N = stations_.size();
  const int R = static_cast<int>(rows.size());
  const int nodes = static_cast<int>(node_xi_.size());
  const double cos_a = std::cos(alpha_rad), sin_a = std::sin(alpha_rad);
  normal.resize(R, N);
  tangential.resize(R, N);
  Eigen::VectorXd leg_xi(nodes), leg_zeta(nodes);
  const double sin2_a = sin_a * sin_a;
  const double* nxi = node_xi_.data();
  const double* neta = node_eta_.data();
  double* lx = leg_xi.data();
  double* lz = leg_zeta.data();
  for (int r = 0; r < R; ++r) {
    const int i = rows[r];
    const double* core2_of = node_core2_.data() + static_cast<std::ptrdiff_t>(cp_surface_[i]) * nodes;
    const double p_xi = cp_xi_[i], p_eta = cp_eta_[i];
    // leg_velocity in the plane (dzeta = 0), written branch-free so that it vectorises: |u x r|^2 =
    // deta^2 + sin^2 a dxi^2; the core is positive and no control point is a node, so nothing divides by 0.
    for (int node = 0; node < nodes; ++node) {
      const double dxi = p_xi - nxi[node], deta = p_eta - neta[node];
      const double core2 = core2_of[node];
      const double rr = std::sqrt(dxi * dxi + deta * deta);
      const double f = kInvFourPi * (1.0 + cos_a * dxi / rr) / (deta * deta + sin2_a * dxi * dxi + core2);
      lx[node] = -f * sin_a * deta;
      lz[node] = f * cos_a * deta;
    }
    for (const SurfaceGrid& grid : surfaces_) {
      for (int j = 0; j < grid.n; ++j) {
        const int g = grid.begin + j, a = grid.node_begin + j, b = a + 1;
        // Horseshoe j: leg into node a (strength -1 along u), bound a -> b, leg out of node b (+1).
        normal(r, g) = bound_normal_(i, g) - (leg_zeta[b] - leg_zeta[a]);
        tangential(r, g) = leg_xi[b] - leg_xi[a];
      }
    }
  }
}

MultiSurfaceLiftingLine::Influence MultiSurfaceLiftingLine::influence(double alpha_rad) const {
  std::vector<int> all(stations_.size());
  for (int i = 0; i < stations_.size(); ++i) all[i] = i;
  Influence out;
  influence_rows(alpha_rad, all, out.normal, out.tangential);
  return out;
}

Eigen::VectorXd MultiSurfaceLiftingLine::expand(const Eigen::VectorXd& g) const {
  Eigen::VectorXd G(stations_.size());
  for (int i = 0; i < stations_.size(); ++i) G[i] = g[unknown_of_[i]];
  return G;
}

void MultiSurfaceLiftingLine::residual(double alpha_rad, const Eigen::VectorXd& G, const Eigen::VectorXd& w,
                                       const Eigen::VectorXd& t, Eigen::VectorXd& R, Eigen::VectorXd* e_n,
                                       Eigen::VectorXd* e_t) const {
  // Row r of w, t belongs to station rows[r]; G holds the unknowns (or all stations), R one per row.
  const int rows = static_cast<int>(w.size());
  const double sin_a = std::sin(alpha_rad), cos_a = std::cos(alpha_rad);
  R.resize(rows);
  if (e_n) e_n->resize(rows);
  if (e_t) e_t->resize(rows);
  const bool reduced = rows == unknowns_ && G.size() == unknowns_;
  for (int r = 0; r < rows; ++r) {
    const int i = reduced ? rep_rows_[r] : r;
    const double normal = sin_a - w[r];   // eq. A.42 with the induced velocity of every surface
    const double tangential = cos_a + t[r];
    const double half_chord = 0.5 * stations_.chord_m[i];
    double cl = 0.0, dcl = 0.0;
    law_.cl_and_slope(normal, tangential, &cl, &dcl);
    R[r] = G[r] - half_chord * cl;  // eq. A.43
    if (e_n) {
      const double q = normal * normal + tangential * tangential;
      (*e_n)[r] = half_chord * dcl * tangential / q;
      (*e_t)[r] = half_chord * dcl * normal / q;
    }
  }
}

Eigen::VectorXd MultiSurfaceLiftingLine::consistency_residual(double alpha_rad, const Eigen::VectorXd& G_m) const {
  const Influence inf = influence(alpha_rad);
  Eigen::VectorXd R;
  residual(alpha_rad, G_m, inf.normal * G_m, inf.tangential * G_m, R, nullptr, nullptr);
  return R;
}

Eigen::MatrixXd MultiSurfaceLiftingLine::consistency_jacobian(double alpha_rad, const Eigen::VectorXd& G_m) const {
  const Influence inf = influence(alpha_rad);
  Eigen::VectorXd R, e_n, e_t;
  residual(alpha_rad, G_m, inf.normal * G_m, inf.tangential * G_m, R, &e_n, &e_t);
  Eigen::MatrixXd J = e_n.asDiagonal() * inf.normal;
  J += e_t.asDiagonal() * inf.tangential;
  J.diagonal().array() += 1.0;
  return J;
}

void MultiSurfaceLiftingLine::finish(double alpha_rad, PlateSolution& sol, const Eigen::VectorXd& t) const {
  const int n = stations_.size();
  const double sin_a = std::sin(alpha_rad), cos_a = std::cos(alpha_rad);
  sol.a_eff_rad.resize(n);
  sol.cl.resize(n);
  sol.cn.resize(n);
  double lift = 0.0, normal = 0.0, drag = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a_eff = std::atan2(sin_a - sol.w[i], cos_a + t[i]);
    sol.a_eff_rad[i] = a_eff;
    sol.cl[i] = law_.cl(a_eff);
    sol.cn[i] = law_.cn(a_eff);
    const double weighted_chord = stations_.weight_m[i] * stations_.chord_m[i];
    lift += weighted_chord * sol.cl[i];
    normal += weighted_chord * sol.cn[i];
    drag += weighted_chord * sol.cl[i] * std::sin(alpha_rad - a_eff);
  }
  sol.CL = lift / stations_.area_m2;
  sol.CN = normal / stations_.area_m2;
  sol.CDi = drag / stations_.area_m2;
}

PlateSolution MultiSurfaceLiftingLine::solve(double alpha_rad, const Eigen::VectorXd& G_initial) const {
  const int N = stations_.size();
  AEROBAT_ASSERT(G_initial.size() == N, "initial circulation has " << G_initial.size() << " entries, need " << N);
  const int h = unknowns_;
  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;

  // Reduced operators: rows at the representative stations, columns folded over mirror pairs.
  Eigen::MatrixXd Wn, Wt;
  reduced_influence(alpha_rad, Wn, Wt);
  Eigen::VectorXd g(h);
  for (int u = 0; u < h; ++u) g[u] = G_initial[rep_rows_[u]];
  // At 90 deg G = 0 solves the equations exactly (w = t = 0, a_eff = 90 deg, c_l = 0: the merged
  // solver's only answer, section "At 90 deg" of docs/lifting-line.md). Past the peak the problem has
  // other answers too (the legs, normal to the plate, then induce a chord-wise velocity); the zero one
  // is taken, as the merged solver's.
  if (std::abs(std::cos(alpha_rad)) < tolerances::kCosineZero) g.setZero();
  Eigen::VectorXd w = Wn * g, t = Wt * g;
  Eigen::VectorXd R, e_n, e_t, delta, g_trial, w_trial, t_trial, R_trial;
  residual(alpha_rad, g, w, t, R, &e_n, &e_t);
  auto norm_of = [&](const Eigen::VectorXd& r) { return r.lpNorm<Eigen::Infinity>() / mean_chord_m_; };
  double norm = norm_of(R);
  Eigen::MatrixXd J(h, h);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(h);
  bool have_factor = false, factor_is_current = false;
  auto factorise = [&]() {
    J.noalias() = e_n.asDiagonal() * Wn;
    J.noalias() += e_t.asDiagonal() * Wt;
    J.diagonal().array() += 1.0;
    lu.compute(J);
    have_factor = factor_is_current = true;
  };
  sol.status = SolveStatus::kMaxIterations;
  int iteration = 0;
  while (true) {
    if (!all_finite(R)) {
      sol.status = SolveStatus::kNonFinite;
      break;
    }
    if (norm <= options_.tolerance) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (iteration == options_.max_iterations) break;
    if (!have_factor) factorise();
    delta = lu.solve(-R);
    const double merit = R.squaredNorm();
    double step = 1.0;
    bool accepted = false;
    if (all_finite(delta)) {
      for (int k = 0; k <= options_.max_backtracks; ++k, step *= 0.5) {
        g_trial = g + step * delta;
        w_trial.noalias() = Wn * g_trial;
        t_trial.noalias() = Wt * g_trial;
        residual(alpha_rad, g_trial, w_trial, t_trial, R_trial, nullptr, nullptr);
        if (all_finite(R_trial) && R_trial.squaredNorm() <= (1.0 - 2.0 * tolerances::kArmijo * step) * merit) {
          accepted = true;
          break;
        }
      }
    }
    if (!accepted) {
      if (!factor_is_current) {
        factorise();
        continue;
      }
      sol.status = SolveStatus::kLineSearchFailed;
      break;
    }
    ++iteration;
    const double previous_norm = norm;
    g.swap(g_trial);
    w.swap(w_trial);
    t.swap(t_trial);
    residual(alpha_rad, g, w, t, R, &e_n, &e_t);
    norm = norm_of(R);
    factor_is_current = false;
    if (!(norm <= options_.reuse_contraction * previous_norm)) have_factor = false;
  }
  sol.iterations = iteration;
  sol.residual = norm;
  sol.G_m = expand(g);
  // Mirror stations see the mirrored (equal) normal and tangential velocities.
  sol.w = expand(w);
  finish(alpha_rad, sol, expand(t));
  return sol;
}

Eigen::VectorXd MultiSurfaceLiftingLine::fourier_coefficients(const Eigen::VectorXd& G_m, int terms) const {
  Eigen::VectorXd A(terms * surface_count());
  for (int k = 0; k < surface_count(); ++k) {
    const SurfaceGrid& grid = surfaces_[k];
    Eigen::MatrixXd B(grid.n, terms);
    for (int i = 0; i < grid.n; ++i) {
      for (int m = 0; m < terms; ++m) B(i, m) = 2.0 * grid.span_m * std::sin((m + 1) * stations_.theta_rad[grid.begin + i]);
    }
    A.segment(k * terms, terms) = (B.transpose() * B).ldlt().solve(B.transpose() * G_m.segment(grid.begin, grid.n));
  }
  return A;
}

PlateSolution MultiSurfaceLiftingLine::solve_truncated(double alpha_rad, int terms, const Eigen::VectorXd& A_initial,
                                                       Eigen::VectorXd* A_out) const {
  const int N = stations_.size(), K = surface_count();
  AEROBAT_ASSERT(terms >= 1 && terms <= surfaces_.front().n, "terms = " << terms << " out of range");
  const int P = terms * K;
  AEROBAT_ASSERT(A_initial.size() == 0 || A_initial.size() == P, "initial coefficients: " << A_initial.size());
  Eigen::MatrixXd G_of_A = Eigen::MatrixXd::Zero(N, P);
  for (int k = 0; k < K; ++k) {
    const SurfaceGrid& grid = surfaces_[k];
    for (int i = 0; i < grid.n; ++i) {
      for (int m = 0; m < terms; ++m) {
        G_of_A(grid.begin + i, k * terms + m) = 2.0 * grid.span_m * std::sin((m + 1) * stations_.theta_rad[grid.begin + i]);
      }
    }
  }
  // In the symmetric subspace (as solve()): the representative stations only, and a surface that is its
  // own mirror image keeps its odd (symmetric) modes; its even modes are held at zero.
  for (int k = 0; k < K; ++k) {
    if (mirror_surface_[k] != k) continue;
    for (int m = 1; m < terms; m += 2) G_of_A.col(k * terms + m).setZero();
  }
  Eigen::MatrixXd G_rep_of_A(unknowns_, P);
  for (int u = 0; u < unknowns_; ++u) G_rep_of_A.row(u) = G_of_A.row(rep_rows_[u]);
  Eigen::MatrixXd Wn, Wt;
  reduced_influence(alpha_rad, Wn, Wt);
  const Eigen::MatrixXd w_of_A = Wn * G_rep_of_A, t_of_A = Wt * G_rep_of_A;

  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;
  Eigen::VectorXd A = A_initial.size() == P ? A_initial : Eigen::VectorXd::Zero(P);
  for (int k = 0; k < K; ++k) {
    if (mirror_surface_[k] != k) continue;
    for (int m = 1; m < terms; m += 2) A[k * terms + m] = 0.0;
  }
  Eigen::VectorXd R, e_n, e_t, R_trial;
  auto evaluate = [&](const Eigen::VectorXd& c, Eigen::VectorXd& res, Eigen::VectorXd* dn, Eigen::VectorXd* dt) {
    residual(alpha_rad, G_rep_of_A * c, w_of_A * c, t_of_A * c, res, dn, dt);
  };
  auto norm_of = [&](const Eigen::VectorXd& r) { return r.lpNorm<Eigen::Infinity>() / mean_chord_m_; };
  evaluate(A, R, &e_n, &e_t);
  double damping = tolerances::kInitialDamping;
  sol.status = SolveStatus::kMaxIterations;
  int iteration = 0;
  const int max_iterations = 10 * options_.max_iterations;
  for (;; ++iteration) {
    if (!all_finite(R)) {
      sol.status = SolveStatus::kNonFinite;
      break;
    }
    const Eigen::MatrixXd J = G_rep_of_A + e_n.asDiagonal() * w_of_A + e_t.asDiagonal() * t_of_A;
    const Eigen::VectorXd gradient = J.transpose() * R;
    const double scale = J.norm() * R.norm();
    if (norm_of(R) <= options_.tolerance ||
        gradient.lpNorm<Eigen::Infinity>() <= tolerances::kStationaryGradient * scale) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (iteration == max_iterations) break;
    const Eigen::MatrixXd H = J.transpose() * J;
    bool accepted = false;
    for (int k = 0; k <= options_.max_backtracks; ++k) {
      Eigen::MatrixXd damped = H;
      damped.diagonal() += damping * H.diagonal().cwiseMax(tolerances::kDiagonalFloor * H.diagonal().maxCoeff());
      const Eigen::VectorXd delta = damped.ldlt().solve(-gradient);
      evaluate(A + delta, R_trial, nullptr, nullptr);
      if (all_finite(R_trial) && R_trial.squaredNorm() < R.squaredNorm()) {
        A += delta;
        damping = std::max(damping / 3.0, tolerances::kMinDamping);
        accepted = true;
        break;
      }
      damping *= 4.0;
    }
    if (!accepted) {
      sol.status = gradient.lpNorm<Eigen::Infinity>() <= tolerances::kStalledStationaryGradient * scale
                    ? SolveStatus::kConverged
                                                                      : SolveStatus::kLineSearchFailed;
      break;
    }
    evaluate(A, R, &e_n, &e_t);
  }
  sol.iterations = iteration;
  sol.residual = norm_of(R);
  sol.G_m = expand(G_rep_of_A * A);
  sol.w = expand(w_of_A * A);
  finish(alpha_rad, sol, expand(t_of_A * A));
  if (A_out) *A_out = A;
  return sol;
}

Eigen::Vector2d MultiSurfaceLiftingLine::induced_at(double alpha_rad, const Eigen::VectorXd& G_m, double x_B_m,
                                                    double s_m, double height_m, int skip_surface) const {
  const double cos_a = std::cos(alpha_rad), sin_a = std::sin(alpha_rad);
  const double p_xi = -x_B_m;
  double w = 0.0, t = 0.0;
  for (int k = 0; k < surface_count(); ++k) {
    if (k == skip_surface) continue;
    const SurfaceGrid& grid = surfaces_[k];
    for (int j = 0; j < grid.n; ++j) {
      const int g = grid.begin + j, a = grid.node_begin + j, b = a + 1;
      double bound = 0.0;
      if (height_m == 0.0) {
        bound = bound_zeta(p_xi, s_m, node_xi_[a], node_eta_[a], node_xi_[b], node_eta_[b],
                           kCrossCoreFraction * stations_.weight_m[g]);
      } else {
        // Off the plane: the general segment law (velocity in xi and zeta).
        const Eigen::Vector3d r1(p_xi - node_xi_[a], s_m - node_eta_[a], height_m);
        const Eigen::Vector3d r2(p_xi - node_xi_[b], s_m - node_eta_[b], height_m);
        const Eigen::Vector3d r0 = r1 - r2;
        const Eigen::Vector3d c = r1.cross(r2);
        const double core = kCrossCoreFraction * stations_.weight_m[g];
        const Eigen::Vector3d v =
            kInvFourPi * c / (c.squaredNorm() + core * core * r0.squaredNorm()) * r0.dot(r1.normalized() - r2.normalized());
        bound = v.z();
        t += G_m[g] * v.x();
      }
      double va_xi, va_zeta, vb_xi, vb_zeta;
      leg_velocity(p_xi - node_xi_[a], s_m - node_eta_[a], height_m, cos_a, sin_a, node_core_[a], &va_xi, &va_zeta);
      leg_velocity(p_xi - node_xi_[b], s_m - node_eta_[b], height_m, cos_a, sin_a, node_core_[b], &vb_xi, &vb_zeta);
      w -= G_m[g] * (bound + vb_zeta - va_zeta);
      t += G_m[g] * (vb_xi - va_xi);
    }
  }
  return {w, t};
}

namespace {

/// Converged solution at alpha by continuation from 0 in steps <= 1 deg.
PlateSolution continued(const MultiSurfaceLiftingLine& solver, double alpha_rad) {
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(alpha_rad) / (math::kPi / 180.0))));
  Eigen::VectorXd G = Eigen::VectorXd::Zero(solver.stations().size());
  PlateSolution sol;
  for (int k = 1; k <= steps; ++k) {
    sol = solver.solve(alpha_rad * k / steps, G);
    if (!sol.converged()) return sol;
    G = sol.G_m;
  }
  return sol;
}

double surface_CL(const MultiSurfaceLiftingLine& solver, const PlateSolution& sol, int k) {
  double lift = 0.0;
  for (int i = solver.surface_begin(k); i < solver.surface_begin(k) + solver.surface_size(k); ++i) {
    lift += sol.stations.weight_m[i] * sol.stations.chord_m[i] * sol.cl[i];
  }
  return lift / solver.surface_area_m2(k);
}

int surface_named(const geometry::Plate& plate, const std::string& name) {
  for (std::size_t k = 0; k < plate.surfaces.size(); ++k) {
    if (plate.surfaces[k].name == name) return static_cast<int>(k);
  }
  std::string known;
  for (const auto& s : plate.surfaces) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError("", 0, "surface", "no surface of the " + std::string(geometry::to_string(plate.kind)) +
                                         " plate has this name (known: " + known + ")", name);
}

/// Mean downwash angle over the tail's control points from every other surface.
double tail_downwash(const MultiSurfaceLiftingLine& solver, const PlateSolution& sol, int tail) {
  const double a = sol.alpha_rad;
  double sum = 0.0, weight = 0.0;
  for (int i = solver.surface_begin(tail); i < solver.surface_begin(tail) + solver.surface_size(tail); ++i) {
    const Eigen::Vector2d wt = solver.induced_at(a, sol.G_m, solver.x_quarter_chord_m()[i], sol.stations.s_m[i], 0.0, tail);
    const double eps = a - std::atan2(std::sin(a) - wt[0], std::cos(a) + wt[1]);
    const double c_ds = sol.stations.chord_m[i] * sol.stations.weight_m[i];
    sum += c_ds * eps;
    weight += c_ds;
  }
  return sum / weight;
}

}  // namespace

WingTailInterference wing_tail_interference(const geometry::Plate& plate, const std::string& wing,
                                            const std::string& tail, const SectionLaw& law, double alpha_rad,
                                            int n) {
  const int wing_index = surface_named(plate, wing), tail_index = surface_named(plate, tail);
  geometry::Plate pair = plate;
  pair.surfaces = {plate.surfaces[wing_index], plate.surfaces[tail_index]};
  const MultiSurfaceLiftingLine solver(pair, n, law);
  constexpr double kStep = 1e-4;
  WingTailInterference out;
  out.alpha_rad = alpha_rad;
  const PlateSolution minus = continued(solver, alpha_rad - kStep);
  const PlateSolution centre = solver.solve(alpha_rad, minus.G_m);
  const PlateSolution plus = solver.solve(alpha_rad + kStep, centre.G_m);
  out.converged = minus.converged() && centre.converged() && plus.converged();
  out.wing_CL = surface_CL(solver, centre, 0);
  out.tail_CL = surface_CL(solver, centre, 1);
  out.wing_lift_slope = (surface_CL(solver, plus, 0) - surface_CL(solver, minus, 0)) / (2.0 * kStep);
  out.tail_lift_slope = (surface_CL(solver, plus, 1) - surface_CL(solver, minus, 1)) / (2.0 * kStep);
  out.downwash_rad = tail_downwash(solver, centre, 1);
  out.downwash_derivative = (tail_downwash(solver, plus, 1) - tail_downwash(solver, minus, 1)) / (2.0 * kStep);
  out.tail_local_lift_slope = out.tail_lift_slope / (1.0 - out.downwash_derivative);
  for (int k = 0; k < 2; ++k) {
    geometry::Plate alone = plate;
    alone.surfaces = {pair.surfaces[k]};
    const MultiSurfaceLiftingLine single(alone, n, law);
    const PlateSolution lo = continued(single, alpha_rad - kStep);
    const PlateSolution hi = single.solve(alpha_rad + kStep, lo.G_m);
    out.converged = out.converged && lo.converged() && hi.converged();
    (k == 0 ? out.isolated_wing_lift_slope : out.isolated_tail_lift_slope) = (hi.CL - lo.CL) / (2.0 * kStep);
  }
  return out;
}

}  // namespace aerobat::aero
