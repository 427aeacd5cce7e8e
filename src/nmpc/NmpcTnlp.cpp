#include "NmpcTnlp.h"

#include <algorithm>
#include <exception>

// Every callback catches: an exception must not cross Ipopt's C++/Fortran frames. Returning false makes Ipopt
// treat the point as an evaluation error (it backtracks, or stops with a status we map).
#define ERRT_GUARDED(expr) \
    try                    \
    {                      \
        return (expr);     \
    }                      \
    catch (...)            \
    {                      \
        return false;      \
    }

errt::detail::NmpcTnlp::NmpcTnlp(const NmpcProblem &problem)
    : problem_(problem), z0_(static_cast<std::size_t>(problem.getNumVariables()), 0.0)
{
}

void errt::detail::NmpcTnlp::reset()
{
    hasSolution_ = false;
    iterations_ = 0;
    lastZL_.clear();
    lastZU_.clear();
    lastLambda_.clear();
}

void errt::detail::NmpcTnlp::keepMultipliers()
{
    if (lastZL_.empty())
        return;
    zL_.swap(lastZL_);
    zU_.swap(lastZU_);
    lambda_.swap(lastLambda_);
    lastZL_.clear();
    lastZU_.clear();
    lastLambda_.clear();
}

bool errt::detail::NmpcTnlp::get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnzJac, Ipopt::Index &nnzHess,
                                          IndexStyleEnum &indexStyle)
{
    n = problem_.getNumVariables();
    m = problem_.getNumConstraints();
    nnzJac = problem_.getJacobianNonZeros();
    nnzHess = problem_.getHessianNonZeros();
    indexStyle = C_STYLE;
    return true;
}

bool errt::detail::NmpcTnlp::get_bounds_info(Ipopt::Index /*n*/, Ipopt::Number *xl, Ipopt::Number *xu, Ipopt::Index m,
                                             Ipopt::Number *gl, Ipopt::Number *gu)
{
    problem_.variableBounds(xl, xu);
    std::fill(gl, gl + m, 0.0);
    std::fill(gu, gu + m, 0.0);
    return true;
}

bool errt::detail::NmpcTnlp::get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number *x, bool initZ,
                                                Ipopt::Number *zL, Ipopt::Number *zU, Ipopt::Index m, bool initLambda,
                                                Ipopt::Number *lambda)
{
    if (initX)
        std::copy(z0_.begin(), z0_.begin() + n, x);
    // Multipliers are only requested with warm_start_init_point = yes; without a previous solve of the same
    // size, start from Ipopt's own defaults (bound multipliers 1, constraint multipliers 0).
    const bool haveMultipliers =
        static_cast<Ipopt::Index>(zL_.size()) == n && static_cast<Ipopt::Index>(lambda_.size()) == m;
    if (initZ)
    {
        if (haveMultipliers)
        {
            std::copy(zL_.begin(), zL_.end(), zL);
            std::copy(zU_.begin(), zU_.end(), zU);
        }
        else
        {
            std::fill(zL, zL + n, 1.0);
            std::fill(zU, zU + n, 1.0);
        }
    }
    if (initLambda)
    {
        if (haveMultipliers)
            std::copy(lambda_.begin(), lambda_.end(), lambda);
        else
            std::fill(lambda, lambda + m, 0.0);
    }
    return true;
}

bool errt::detail::NmpcTnlp::eval_f(Ipopt::Index /*n*/, const Ipopt::Number *x, bool /*newX*/, Ipopt::Number &f)
{
    ERRT_GUARDED(problem_.objective(x, f))
}

bool errt::detail::NmpcTnlp::eval_grad_f(Ipopt::Index /*n*/, const Ipopt::Number *x, bool /*newX*/, Ipopt::Number *g)
{
    ERRT_GUARDED(problem_.gradient(x, g))
}

bool errt::detail::NmpcTnlp::eval_g(Ipopt::Index /*n*/, const Ipopt::Number *x, bool /*newX*/, Ipopt::Index /*m*/,
                                    Ipopt::Number *g)
{
    ERRT_GUARDED(problem_.constraints(x, g))
}

bool errt::detail::NmpcTnlp::eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number *x, bool /*newX*/, Ipopt::Index /*m*/,
                                        Ipopt::Index /*nnz*/, Ipopt::Index *rows, Ipopt::Index *cols,
                                        Ipopt::Number *values)
{
    try
    {
        if (values == nullptr)
        {
            problem_.jacobianStructure(rows, cols);
            return true;
        }
        return problem_.jacobianValues(x, values);
    }
    catch (...)
    {
        return false;
    }
}

bool errt::detail::NmpcTnlp::eval_h(Ipopt::Index /*n*/, const Ipopt::Number *x, bool /*newX*/, Ipopt::Number objFactor,
                                    Ipopt::Index /*m*/, const Ipopt::Number *lambda, bool /*newLambda*/,
                                    Ipopt::Index /*nnz*/, Ipopt::Index *rows, Ipopt::Index *cols, Ipopt::Number *values)
{
    try
    {
        if (values == nullptr)
        {
            problem_.hessianStructure(rows, cols);
            return true;
        }
        return problem_.hessianValues(x, objFactor, lambda, values);
    }
    catch (...)
    {
        return false;
    }
}

void errt::detail::NmpcTnlp::finalize_solution(Ipopt::SolverReturn /*status*/, Ipopt::Index n, const Ipopt::Number *x,
                                               const Ipopt::Number *zL, const Ipopt::Number *zU, Ipopt::Index m,
                                               const Ipopt::Number *, const Ipopt::Number *lambda,
                                               Ipopt::Number /*objValue*/, const Ipopt::IpoptData *,
                                               Ipopt::IpoptCalculatedQuantities *)
{
    if (x == nullptr)
        return;
    z_.assign(x, x + n);
    hasSolution_ = true;
    if (zL != nullptr && zU != nullptr && (lambda != nullptr || m == 0))
    {
        lastZL_.assign(zL, zL + n);
        lastZU_.assign(zU, zU + n);
        lastLambda_.assign(lambda, lambda + m);
    }
}

bool errt::detail::NmpcTnlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                                   const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *)
{
    iterations_ = static_cast<unsigned int>(std::max<Ipopt::Index>(iter, 0));
    return true;
}
