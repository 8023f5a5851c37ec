#include "aerobat/identification/identify.h"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <limits>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>

#include "aerobat/dynamics/propeller.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/hex.h"
#include "shooting.h"

namespace aerobat::identification {

namespace {

using namespace shooting;  // NOLINT: the model and intervals of shooting.h

/// Huber's reweighting stops when the estimate moves by less than this fraction of its norm (or of 1):
/// settled to a few thousand units of rounding (docs/identification.md, "Robust loss").
constexpr double kReweightingSettled = 1e-12;
/// The floor on |r| in Huber's weight c s / |r|: keeps the weight finite for an equation fitted exactly.
constexpr double kResidualFloor = 1e-300;
/// Output error starts with the plate constants at least this [kg/m]: a negative start makes the wake
/// terms' forces push along the flow and can keep the solver from ever recovering.
constexpr double kMinStartConstant_kg_m = 1e-3;
/// The slack on a node's spacing [s]: a time difference of node_interval_s to rounding still makes a node.
constexpr double kNodeSpacingSlack_s = 1e-12;
/// The continuity residuals' weight, times the measurement's 1 / sigma (docs/identification.md, section
/// 4): a defect of 10^-3 sigma costs as much as a one-sigma measurement residual.
constexpr double kContinuityWeight = 1e3;
/// Ceres's function and gradient tolerances and its parameter tolerance (docs/identification.md,
/// "Solver"): near the rounding of the cost and the parameters, so convergence means they stopped moving.
constexpr double kSolverFunctionTolerance = 1e-14;
constexpr double kSolverGradientTolerance = 1e-14;
constexpr double kSolverParameterTolerance = 1e-12;

std::vector<Parameter> named(const Model& m, const double* theta, const Eigen::VectorXd& errors) {
  std::vector<Parameter> out = {{"k_h", "kg/m"}, {"k_hp", "kg/m"}, {"k_v", "kg/m"}, {"k_vp", "kg/m"}};
  if (m.thrust_gain) out.push_back({"thrust_gain", "-"});
  if (m.damping) {
    out.push_back({"d_x", "kg/s"});
    out.push_back({"d_y", "kg/s"});
    out.push_back({"d_z", "kg/s"});
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].value = theta[i];
    out[i].standard_error = errors[static_cast<Eigen::Index>(i)];
  }
  return out;
}

/// Equation error: m (v' + w x v - R^T g) = F_b(theta), linear in theta, from finite-difference (or
/// accelerometer) accelerations. Returns the estimate and its standard errors.
/// 1.4826 x the median of |r|: the standard deviation of Gaussian residuals, unmoved by a few outliers.
double robust_sigma(const Eigen::VectorXd& r) {
  std::vector<double> a(r.data(), r.data() + r.size());
  for (double& x : a) x = std::abs(x);
  if (a.empty()) return 0.0;
  std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
  return 1.4826 * a[a.size() / 2];
}

std::vector<Parameter> equation_error(const Model& m, const FlightLog& log, std::vector<double>& theta, bool huber,
                                      double noise_floor_N, std::vector<std::size_t>& outlier_rows) {
  const int n = m.parameter_count();
  const std::size_t N = log.size();
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  std::vector<std::size_t> row_of;  // the log row of each equation
  for (std::size_t i = 1; i + 1 < N; ++i) {
    const dynamics::RigidBodyState& s = log.state[i];
    const Eigen::Vector3d v = s.v_B_mps, w = s.w_B_radps;
    Eigen::Vector3d force_per_mass;  // F_b / m
    if (!log.specific_force_B_mps2.empty()) {
      force_per_mass = log.specific_force_B_mps2[i];
    } else {
      const Eigen::Vector3d v_dot = (log.state[i + 1].v_B_mps - log.state[i - 1].v_B_mps) / (log.t_s[i + 1] - log.t_s[i - 1]);
      force_per_mass = v_dot + w.cross(v) - s.q_IB.conjugate() * Eigen::Vector3d(0, 0, kGravity);
    }
    const double T = log.thrust_N[i];
    const dynamics::InPlaneSpeeds<double> speeds =
        dynamics::in_plane_speeds(v, dynamics::static_wake_mps(T, m.rho_A), dynamics::ExactInPlaneSpeed{});
    // The law (dynamics/simple_force.h) is linear in its constants: its columns are the law at unit ones.
    auto column_h = [&](double k_h, double k_hp) { return dynamics::horizontal_plate_force_N(k_h, k_hp, speeds, v.z()); };
    auto column_v = [&](double k_v, double k_vp) { return dynamics::vertical_plate_force_N(k_v, k_vp, speeds, v.y()); };
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
      double b = m.mass * force_per_mass[axis];
      if (axis == 0) {
        if (!m.thrust_gain && !m.damping) continue;  // nothing to learn from F_x = T
        if (m.thrust_gain) row[4] = T; else b -= T;
      } else if (axis == 1) {
        row[2] = column_v(1.0, 0.0);
        row[3] = column_v(0.0, 1.0);
      } else {
        row[0] = column_h(1.0, 0.0);
        row[1] = column_h(0.0, 1.0);
      }
      if (m.damping) row[4 + (m.thrust_gain ? 1 : 0) + axis] = -v[axis];
      rows.push_back(row);
      rhs.push_back(b);
      row_of.push_back(i);
    }
  }
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), n);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    A.row(static_cast<Eigen::Index>(r)) = rows[r];
    b[static_cast<Eigen::Index>(r)] = rhs[r];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < n) {
    throw InputError(log.source, 0, "", "the log does not excite every parameter (equation-error rank " +
                                            std::to_string(qr.rank()) + " of " + std::to_string(n) + ")");
  }
  Eigen::VectorXd x = qr.solve(b);
  // Huber's M-estimate by iteratively reweighted least squares (Huber 1964; Holland and Welsch 1977,
  // docs/references.md): weight min(1, c s / |r|) with c = 1.345 (95 % efficiency for Gaussian
  // residuals) and s the robust sigma, until the estimate stops moving.
  constexpr double kHuberC = 1.345;
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(A.rows());
  for (int iteration = 0; huber && iteration < 50; ++iteration) {
    const Eigen::VectorXd r = A * x - b;
    const double s = std::max(robust_sigma(r), noise_floor_N);
    if (!(s > 0.0)) break;
    for (Eigen::Index k = 0; k < r.size(); ++k) {
      weight[k] = std::min(1.0, kHuberC * s / std::max(std::abs(r[k]), kResidualFloor));
    }
    const Eigen::VectorXd sw = weight.cwiseSqrt();
    const Eigen::VectorXd next = (sw.asDiagonal() * A).colPivHouseholderQr().solve(sw.asDiagonal() * b);
    const bool settled = (next - x).norm() <= kReweightingSettled * std::max(1.0, x.norm());
    x = next;
    if (settled) break;
  }
  Eigen::VectorXd r = A * x - b;
  const double s = std::max(robust_sigma(r), noise_floor_N);
  bool rejected = false;
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    const std::size_t row = row_of[static_cast<std::size_t>(k)];
    if (std::abs(r[k]) > kOutlierSigmas * s) {
      if (outlier_rows.empty() || outlier_rows.back() != row) outlier_rows.push_back(row);
      if (huber) weight[k] = 0.0, rejected = true;  // Huber's weight still lets a 1000-sigma row pull
    }
  }
  if (rejected) {
    const Eigen::VectorXd sw = weight.cwiseSqrt();
    x = (sw.asDiagonal() * A).colPivHouseholderQr().solve(sw.asDiagonal() * b);
    r = A * x - b;
  }
  const Eigen::VectorXd wr = weight.cwiseSqrt().asDiagonal() * r;
  const double s2 = wr.squaredNorm() / std::max<double>(1.0, static_cast<double>(A.rows() - n));
  const Eigen::MatrixXd AtWA = A.transpose() * weight.asDiagonal() * A;
  const Eigen::VectorXd errors = (s2 * AtWA.inverse()).diagonal().cwiseSqrt();
  theta.assign(x.data(), x.data() + n);
  return named(m, theta.data(), errors);
}

/// The covariance (J^T J)^-1 of theta alone at the solution, J the Jacobian that ceres::Covariance
/// uses (the loss's correction applied, each quaternion in its manifold's 3-dimensional tangent
/// space), by orthogonal elimination along the chain of intervals: interval j's rows touch only node
/// j, node j + 1 and theta, so a Householder QR of [what is left of node j | node j + 1 | theta] per
/// interval removes node j and hands node j + 1's and theta's triangle to the next, and the last one
/// leaves R_theta, with (J^T J)^-1's theta block = (R_theta^T R_theta)^-1. A QR of J, as Ceres's
/// SPARSE_QR covariance does with SuiteSparseQR over the whole 73 000 x 1 444 Jacobian of the 60 s
/// log (0.85 s of its 4.4 s), but in 120 dense 624 x 28 pieces. False, as ceres::Covariance's rank
/// test, if a pivot is below SuiteSparseQR's default tolerance 20 (rows + columns) eps max |column|
/// (J numerically rank deficient) or J is not finite.
bool theta_covariance(ceres::Problem& problem, const std::vector<std::vector<double*>>& node_blocks, int tangent_size,
                      double* theta, int n, const std::vector<ceres::ResidualBlockId>& intervals, Eigen::MatrixXd& C) {
  ceres::Problem::EvaluateOptions options;
  for (const std::vector<double*>& node : node_blocks) options.parameter_blocks.insert(options.parameter_blocks.end(), node.begin(), node.end());
  options.parameter_blocks.push_back(theta);
  options.residual_blocks = intervals;
  options.apply_loss_function = true;
  ceres::CRSMatrix J;
  if (!problem.Evaluate(options, nullptr, nullptr, nullptr, &J)) return false;
  const int K = static_cast<int>(node_blocks.size()), theta_column = tangent_size * K;
  Eigen::VectorXd column_squares = Eigen::VectorXd::Zero(J.num_cols);
  for (std::size_t e = 0; e < J.values.size(); ++e) {
    if (!std::isfinite(J.values[e])) return false;
    column_squares[J.cols[e]] += J.values[e] * J.values[e];
  }
  const double tolerance = 20.0 * (J.num_rows + J.num_cols) * std::numeric_limits<double>::epsilon() * std::sqrt(column_squares.maxCoeff());
  // carry: node j's and theta's rows left by the intervals before j, columns [node j | theta].
  Eigen::MatrixXd carry = Eigen::MatrixXd::Zero(0, tangent_size + n);
  int row = 0;
  for (int j = 0; j < K; ++j) {
    const bool last = j + 1 == K;
    const int columns = (last ? 1 : 2) * tangent_size + n;
    const int rows = problem.GetCostFunctionForResidualBlock(intervals[static_cast<std::size_t>(j)])->num_residuals();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(carry.rows() + rows, columns);
    M.topLeftCorner(carry.rows(), tangent_size) = carry.leftCols(tangent_size);
    M.topRightCorner(carry.rows(), n) = carry.rightCols(n);
    for (int k = 0; k < rows; ++k, ++row) {
      for (int e = J.rows[static_cast<std::size_t>(row)]; e < J.rows[static_cast<std::size_t>(row) + 1]; ++e) {
        const int c = J.cols[static_cast<std::size_t>(e)];
        const int local = c >= theta_column ? columns - n + (c - theta_column) : c - tangent_size * j;
        if (local < 0 || local >= columns) return false;  // not this interval's column: cannot happen
        M(carry.rows() + k, local) = J.values[static_cast<std::size_t>(e)];
      }
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(columns, columns);
    const Eigen::Index kept = std::min<Eigen::Index>(M.rows(), columns);
    R.topRows(kept) = qr.matrixQR().topRows(kept).triangularView<Eigen::Upper>();
    for (Eigen::Index i = 0; i < (last ? columns : tangent_size); ++i) {
      if (!(std::abs(R(i, i)) > tolerance)) return false;
    }
    carry = R.bottomRightCorner(columns - tangent_size, columns - tangent_size);
  }
  // After the last interval the carry is R_theta (n x n, upper triangular).
  const Eigen::MatrixXd R_inverse = carry.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(n, n));
  C = R_inverse * R_inverse.transpose();
  return true;
}

}  // namespace

const io::NameTable<RobustLoss>& robust_loss_names() {
  static const io::NameTable<RobustLoss> table = {{"huber", RobustLoss::kHuber}, {"none", RobustLoss::kNone}};
  return table;
}

const char* to_string(RobustLoss loss) { return io::name_of(robust_loss_names(), loss).c_str(); }

void IdentifyOptions::validate() const {
  io::require_finite_positive("node_interval_s", node_interval_s);
  io::require_finite_positive("huber_scale", huber_scale);
  io::require_finite_positive("sigma_position_m", sigma_position_m);
  io::require_finite_positive("sigma_attitude_rad", sigma_attitude_rad);
  io::require_finite_positive("sigma_velocity_mps", sigma_velocity_mps);
  io::require_finite_positive("sigma_rate_radps", sigma_rate_radps);
  io::require_count("max_iterations", max_iterations, 1, kMaxIdentifyIterations);
  io::require_count("threads", threads, 1, kMaxIdentifyThreads);
}

IdentificationResult identify(const FlightLog& log, const geometry::Planform& planform, const IdentifyOptions& o) {
  o.validate();
  const bool huber = o.loss == RobustLoss::kHuber;
  if (log.planform_fingerprint && *log.planform_fingerprint != planform.fingerprint()) {
    throw InputError(log.source, 1, "planform_fingerprint",
                     std::string("recorded for another planform: the log's is '") + log.aircraft + "' (fingerprint " +
                         io::hex16(*log.planform_fingerprint) + "), " + planform.source_file + " is '" + planform.name + "' (fingerprint " +
                         io::hex16(planform.fingerprint()) + "); a different geometry, density or mass properties, even under the same name");
  }
  if (!planform.mass || !planform.propeller) {
    throw InputError(planform.source_file, 0, planform.mass ? "propeller" : "mass_properties",
                     "identification needs the planform's mass_properties and propeller");
  }
  Model m{planform.mass->mass_kg, planform.mass->inertia_B_kg_m2, planform.mass->inertia_B_kg_m2.inverse(),
          planform.air_density_kg_m3 * planform.propeller->disc_area_m2(), dynamics::PropellerModel::from_planform(planform),
          o.thrust_gain, o.linear_damping};
  IdentificationResult result;
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> theta;
  // The residuals' scale is never taken below what the stated velocity noise alone gives a central
  // difference: m sigma_v / (sqrt(2) dt) at the median step. On a noise-free log the median absolute
  // residual is the tiny truncation error, and rows near a kink of the reference would count as outliers.
  std::vector<double> steps;
  for (std::size_t i = 1; i < log.size(); ++i) steps.push_back(log.t_s[i] - log.t_s[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double noise_floor_N = m.mass * o.sigma_velocity_mps / (std::sqrt(2.0) * steps[steps.size() / 2]);
  result.equation_error = equation_error(m, log, theta, huber, noise_floor_N, result.outlier_rows);
  // Output error starts from the equation-error estimate, with the plate constants floored at a small
  // positive value: a negative start (noisy accelerations, little excitation) makes the wake terms'
  // forces push along the flow and can keep the solver from ever recovering.
  for (std::size_t i = 0; i < 4; ++i) theta[i] = std::max(theta[i], kMinStartConstant_kg_m);
  result.parameters = result.equation_error;
  result.solver_report = "linear least squares (equation error)";
  result.converged = true;
  const int n = m.parameter_count();
  result.correlation = Eigen::MatrixXd::Identity(n, n);
  if (!o.output_error) {
    result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // Multiple shooting: a node every node_interval_s, its state the log's measurement to start with.
  const std::size_t N = log.size();
  // A node's state starts at its row's measurement: never at a row the outlier test flagged (a node
  // at a row of r = 2000 rad/s integrated its interval to NaN); the node moves to the next clean row.
  // With the Huber loss the flagged rows' measurements are also left out of the residuals: Ceres's
  // loss acts on a whole interval's block, which bounds a bad row's pull but does not remove it.
  std::vector<bool> flagged(N, false);
  for (std::size_t row : result.outlier_rows) flagged[row] = true;
  std::vector<std::size_t> nodes = {0};
  for (std::size_t i = 1; i < N; ++i) {
    const bool spaced = log.t_s[i] - log.t_s[nodes.back()] >= o.node_interval_s - kNodeSpacingSlack_s;
    if (spaced && i + 1 < N && !flagged[i]) nodes.push_back(i);
  }
  const bool translational = o.rotation_from_log;
  std::vector<std::array<double, 13>> x(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const dynamics::RigidBodyState& s = log.state[nodes[j]];
    x[j] = {s.p_I_m.x(), s.p_I_m.y(), s.p_I_m.z(), s.q_IB.w(), s.q_IB.x(), s.q_IB.y(), s.q_IB.z(),
            s.v_B_mps.x(), s.v_B_mps.y(), s.v_B_mps.z(), s.w_B_radps.x(), s.w_B_radps.y(), s.w_B_radps.z()};
  }
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> intervals;
  std::vector<std::vector<double*>> node_blocks(nodes.size());
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    node_blocks[j] = translational ? std::vector<double*>{&x[j][0], &x[j][7]} : std::vector<double*>{&x[j][0], &x[j][3], &x[j][7], &x[j][10]};
  }
  const double inv_sigma[4] = {1.0 / o.sigma_position_m, 1.0 / o.sigma_attitude_rad, 1.0 / o.sigma_velocity_mps,
                               1.0 / o.sigma_rate_radps};
  for (std::size_t j = 0; translational && j < nodes.size(); ++j) {
    const bool last = j + 1 == nodes.size();
    TranslationalInterval interval{&m, &log, nodes[j], last ? N : nodes[j + 1], last, inv_sigma[0], inv_sigma[2],
                                   kContinuityWeight};
    if (huber) interval.rejected = &flagged;
    ceres::CostFunction* cost = interval_cost(interval, n);
    const std::size_t samples = interval.end - interval.begin;
    std::vector<double*> blocks = {&x[j][0], &x[j][7], theta.data()};
    if (!last) {
      blocks.push_back(&x[j + 1][0]);
      blocks.push_back(&x[j + 1][7]);
    }
    ceres::LossFunction* loss = huber ? new ceres::HuberLoss(o.huber_scale) : nullptr;
    intervals.push_back(problem.AddResidualBlock(cost, loss, blocks));
    result.residual_count += static_cast<int>(6 * samples + (last ? 0 : 6));
  }
  for (std::size_t j = 0; !translational && j < nodes.size(); ++j) {
    const bool last = j + 1 == nodes.size();
    ShootingInterval interval{&m, &log, nodes[j], last ? N : nodes[j + 1], last, {}, kContinuityWeight};
    std::copy(inv_sigma, inv_sigma + 4, interval.inv_sigma);
    if (huber) interval.rejected = &flagged;
    ceres::CostFunction* cost = interval_cost(interval, n);
    const std::size_t samples = interval.end - interval.begin;
    std::vector<double*> blocks = {&x[j][0], &x[j][3], &x[j][7], &x[j][10], theta.data()};
    if (!last) {
      for (int offset : {0, 3, 7, 10}) blocks.push_back(&x[j + 1][static_cast<std::size_t>(offset)]);
    }
    ceres::LossFunction* loss = huber ? new ceres::HuberLoss(o.huber_scale) : nullptr;
    intervals.push_back(problem.AddResidualBlock(cost, loss, blocks));
    problem.SetManifold(&x[j][3], new ceres::QuaternionManifold);
    result.residual_count += static_cast<int>(12 * samples + (last ? 0 : 12));
  }
  result.nodes = static_cast<int>(nodes.size());
  // Free parameters: 12 per node in the full state (the quaternion has 3 degrees of freedom), 6 in the
  // translational one.
  result.parameter_count = (translational ? 6 : 12) * result.nodes + n;

  ceres::Solver::Options options;
  options.linear_solver_type = o.sparse ? ceres::SPARSE_NORMAL_CHOLESKY : ceres::DENSE_QR;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = kSolverFunctionTolerance;
  options.gradient_tolerance = kSolverGradientTolerance;
  options.parameter_tolerance = kSolverParameterTolerance;
  options.num_threads = o.threads;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.solver_report = summary.BriefReport();
  result.iterations = static_cast<int>(summary.iterations.size());
  const double dof = std::max(1.0, static_cast<double>(result.residual_count - result.parameter_count));
  result.rms_normalised_residual = std::sqrt(2.0 * summary.final_cost / static_cast<double>(result.residual_count));

  Eigen::VectorXd errors = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  Eigen::MatrixXd C(n, n);
  if (theta_covariance(problem, node_blocks, translational ? 6 : 12, theta.data(), n, intervals, C)) {
    // Residuals are whitened by the stated sigmas; scale by the reduced chi-square so that wrong sigmas
    // do not make the intervals wrong. With the Huber loss, the covariance already carries each
    // block's weight rho'(s_j) (the loss's slope at the block's squared norm s_j), so the chi-square is
    // sum_j rho'(s_j) s_j / dof = sum_j min(s_j, a sqrt(s_j)) / dof (a: the Huber scale), not the
    // robustified cost 2 final_cost / dof: that one inflated the standard errors by about 1.4 on a log
    // with exactly the stated noise (tests/identification/identification_test.cc, the two-sided coverage test).
    double weighted_squares = 0.0;
    std::vector<ceres::ResidualBlockId> residual_blocks;
    problem.GetResidualBlocks(&residual_blocks);
    for (const ceres::ResidualBlockId id : residual_blocks) {
      double half_squares = 0.0;
      problem.EvaluateResidualBlock(id, /*apply_loss_function=*/false, &half_squares, nullptr, nullptr);
      const double squares = 2.0 * half_squares, a = o.huber_scale;
      weighted_squares += huber && squares > a * a ? a * std::sqrt(squares) : squares;
    }
    C *= weighted_squares / dof;
    errors = C.diagonal().cwiseSqrt();
    result.correlation = C.array() / (errors * errors.transpose()).array();
  }
  result.parameters = named(m, theta.data(), errors);
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace aerobat::identification
