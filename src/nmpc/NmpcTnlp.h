#pragma once

#include "NmpcProblem.h"

#include <IpTNLP.hpp>

#include <vector>

namespace errt::detail
{
    /**
     * @brief Ipopt's view of an NmpcProblem: forwards every callback, holds the starting point (and the
     *        multipliers for a warm start) and receives the final iterate.
     */
    class NmpcTnlp : public Ipopt::TNLP
    {
    public:
        /** @brief An adapter for @p problem (kept by reference; must outlive the adapter's use). */
        explicit NmpcTnlp(const NmpcProblem &problem);

        /** @brief The starting point (size = number of variables). */
        std::vector<double> &startingPoint() { return z0_; }

        /** @brief The final iterate. */
        const std::vector<double> &solution() const { return z_; }
        /** @brief True once finalize_solution() received a final iterate. */
        bool hasSolution() const { return hasSolution_; }
        /** @brief True if the multipliers of a previous solve of this size are stored (see keepMultipliers()). */
        bool hasMultipliers() const { return !zL_.empty(); }
        /** @brief Keep the last solve's final multipliers for later warm starts (the solver does so when it keeps
         * that solve's inputs, so that a warm start's inputs and multipliers come from the same solve). */
        void keepMultipliers();
        /** @brief Iterations counted by intermediate_callback(). */
        unsigned int iterations() const { return iterations_; }
        /** @brief Forget the result of the previous solve (not the multipliers). */
        void reset();

        bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnzJac, Ipopt::Index &nnzHess,
                          IndexStyleEnum &indexStyle) override;
        bool get_bounds_info(Ipopt::Index n, Ipopt::Number *xl, Ipopt::Number *xu, Ipopt::Index m, Ipopt::Number *gl,
                             Ipopt::Number *gu) override;
        bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number *x, bool initZ, Ipopt::Number *zL,
                                Ipopt::Number *zU, Ipopt::Index m, bool initLambda, Ipopt::Number *lambda) override;
        bool eval_f(Ipopt::Index n, const Ipopt::Number *x, bool newX, Ipopt::Number &f) override;
        bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool newX, Ipopt::Number *g) override;
        bool eval_g(Ipopt::Index n, const Ipopt::Number *x, bool newX, Ipopt::Index m, Ipopt::Number *g) override;
        bool eval_jac_g(Ipopt::Index n, const Ipopt::Number *x, bool newX, Ipopt::Index m, Ipopt::Index nnz,
                        Ipopt::Index *rows, Ipopt::Index *cols, Ipopt::Number *values) override;
        bool eval_h(Ipopt::Index n, const Ipopt::Number *x, bool newX, Ipopt::Number objFactor, Ipopt::Index m,
                    const Ipopt::Number *lambda, bool newLambda, Ipopt::Index nnz, Ipopt::Index *rows,
                    Ipopt::Index *cols, Ipopt::Number *values) override;
        void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number *x,
                               const Ipopt::Number *zL, const Ipopt::Number *zU, Ipopt::Index m, const Ipopt::Number *g,
                               const Ipopt::Number *lambda, Ipopt::Number objValue, const Ipopt::IpoptData *ipData,
                               Ipopt::IpoptCalculatedQuantities *ipCq) override;
        bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number objValue,
                                   Ipopt::Number infPr, Ipopt::Number infDu, Ipopt::Number mu, Ipopt::Number dNorm,
                                   Ipopt::Number regularizationSize, Ipopt::Number alphaDu, Ipopt::Number alphaPr,
                                   Ipopt::Index lsTrials, const Ipopt::IpoptData *ipData,
                                   Ipopt::IpoptCalculatedQuantities *ipCq) override;

    private:
        const NmpcProblem &problem_;
        std::vector<double> z0_;
        std::vector<double> z_, zL_, zU_, lambda_;
        std::vector<double> lastZL_, lastZU_, lastLambda_;  // the last solve's, until keepMultipliers()
        bool hasSolution_{false};
        unsigned int iterations_{0};
    };
}  // namespace errt::detail
