#pragma once
// The same linearised problem as AICO's messages, as one sparse block-tridiagonal system over
// q_1 .. q_T (size T n), factorised by CHOLMOD's supernodal Cholesky (through Eigen). For
// fixed linearisations both give the same MAP trajectory (tests/motion/aico_test.cpp); rai's
// KOMO solves systems of this kind.

#include <Eigen/Core>

#include "nidplan/motion/aico_messages.h"

namespace nidplan::motion {

/// The MAP trajectory ((T + 1) x n, row 0 = q_0). The Hessian has diagonal blocks
/// 2W + R_t (W + R_T + terminal precision at T) and off-diagonal blocks -W.
/// std::runtime_error if CHOLMOD finds it not positive definite.
Eigen::MatrixXd solveSparse(const LinearisedChain& chain);

}  // namespace nidplan::motion
