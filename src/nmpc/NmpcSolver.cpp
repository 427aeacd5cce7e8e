#include <errt/nmpc/NmpcSolver.h>

#include <errt/Exception.h>

#include "MultipleShootingProblem.h"
#include "SingleShootingProblem.h"
#include "NmpcTnlp.h"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace
{
    using Status = errt::NmpcSummary::Status;

    Status mapStatus(Ipopt::ApplicationReturnStatus status)
    {
        switch (status)
        {
            case Ipopt::Solve_Succeeded:
                return Status::Success;
            case Ipopt::Solved_To_Acceptable_Level:
            case Ipopt::Feasible_Point_Found:
                return Status::AcceptableLevel;
            case Ipopt::Maximum_Iterations_Exceeded:
                return Status::IterationLimit;
            case Ipopt::Maximum_CpuTime_Exceeded:
                return Status::TimeLimit;
            case Ipopt::Restoration_Failed:
                return Status::RestorationFailed;
            case Ipopt::Infeasible_Problem_Detected:
            case Ipopt::Diverging_Iterates:
                return Status::Infeasible;
            case Ipopt::Search_Direction_Becomes_Too_Small:
            case Ipopt::Error_In_Step_Computation:
            case Ipopt::Invalid_Number_Detected:
                return Status::NumericalError;
            case Ipopt::Not_Enough_Degrees_Of_Freedom:
            case Ipopt::Invalid_Problem_Definition:
            case Ipopt::Invalid_Option:
                return Status::InvalidInput;
            default:
                return Status::InternalError;
        }
    }

    const char *statusText(Ipopt::ApplicationReturnStatus status)
    {
        switch (status)
        {
            case Ipopt::Solve_Succeeded:
                return "Solve_Succeeded";
            case Ipopt::Solved_To_Acceptable_Level:
                return "Solved_To_Acceptable_Level";
            case Ipopt::Infeasible_Problem_Detected:
                return "Infeasible_Problem_Detected";
            case Ipopt::Search_Direction_Becomes_Too_Small:
                return "Search_Direction_Becomes_Too_Small";
            case Ipopt::Diverging_Iterates:
                return "Diverging_Iterates";
            case Ipopt::User_Requested_Stop:
                return "User_Requested_Stop";
            case Ipopt::Feasible_Point_Found:
                return "Feasible_Point_Found";
            case Ipopt::Maximum_Iterations_Exceeded:
                return "Maximum_Iterations_Exceeded";
            case Ipopt::Restoration_Failed:
                return "Restoration_Failed";
            case Ipopt::Error_In_Step_Computation:
                return "Error_In_Step_Computation";
            case Ipopt::Maximum_CpuTime_Exceeded:
                return "Maximum_CpuTime_Exceeded";
            case Ipopt::Not_Enough_Degrees_Of_Freedom:
                return "Not_Enough_Degrees_Of_Freedom";
            case Ipopt::Invalid_Problem_Definition:
                return "Invalid_Problem_Definition";
            case Ipopt::Invalid_Option:
                return "Invalid_Option";
            case Ipopt::Invalid_Number_Detected:
                return "Invalid_Number_Detected";
            case Ipopt::Unrecoverable_Exception:
                return "Unrecoverable_Exception";
            case Ipopt::NonIpopt_Exception_Thrown:
                return "NonIpopt_Exception_Thrown";
            case Ipopt::Insufficient_Memory:
                return "Insufficient_Memory";
            case Ipopt::Internal_Error:
                return "Internal_Error";
        }
        return "Unknown_Status";
    }

    bool allFinite(const Eigen::VectorXd &v)
    {
        return v.allFinite();
    }

    bool same(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
        return a.size() == b.size() && a == b;
    }

    /**
     * Debian's MUMPS 5.5 (sequential) keeps module-level state in its load-balancing code: two solves running
     * at once in two threads, even on separate Ipopt applications, abort the process ("PB allocation in
     * DMUMPS_LOAD_INIT", then a Fortran runtime error). Everything that may enter MUMPS (solves, and the
     * destruction of Ipopt objects, which frees MUMPS instances) holds this lock: separate solvers are safe in
     * separate threads, but their solves run one at a time.
     */
    std::mutex &mumpsMutex()
    {
        static std::mutex mutex;
        return mutex;
    }
}  // namespace

class errt::NmpcSolver::Impl
{
public:
    Impl(std::shared_ptr<const DynamicsModel> model, const NmpcOptions &options) : model_(std::move(model))
    {
        if (!model_)
            throw Exception("NmpcSolver: the dynamics model must not be null");
        // No console journal unless asked for: Ipopt stays silent, banner included.
        app_ = new Ipopt::IpoptApplication(true, false);
        setOptions(options);
        std::istringstream noOptionsFile;  // Initialize() would otherwise read ./ipopt.opt
        if (app_->Initialize(noOptionsFile) != Ipopt::Solve_Succeeded)
            throw Exception("NmpcSolver: Ipopt failed to initialise");
    }

    void setOptions(const NmpcOptions &options)
    {
        std::string error;
        if (!options.isValid(*model_, &error))
            throw Exception("NmpcSolver: invalid options: " + error);
        const NmpcOptions &o = options_;
        const bool rebuild =
            !problem_ || options.horizon != o.horizon || options.formulation != o.formulation ||
            options.hessian != o.hessian || options.sampleTime != o.sampleTime ||
            !same(options.stateWeights, o.stateWeights) || !same(options.inputWeights, o.inputWeights) ||
            !same(options.inputRateWeights, o.inputRateWeights) || !same(options.inputReference, o.inputReference) ||
            !same(options.getPreviousInput(), o.getPreviousInput()) ||
            !same(options.inputLowerBounds, o.inputLowerBounds) || !same(options.inputUpperBounds, o.inputUpperBounds);
        const bool sameStructure = problem_ && options.horizon == options_.horizon;
        applyIpoptOptions(options);
        options_ = options;
        if (rebuild)
        {
            if (options_.formulation == NmpcOptions::Formulation::SingleShooting)
                problem_ = std::make_unique<detail::SingleShootingProblem>(*model_, options_);
            else
                problem_ = std::make_unique<detail::MultipleShootingProblem>(*model_, options_);
            // The adapter refers to the problem: a new problem needs a new adapter, and with it a fresh
            // OptimizeTNLP (Ipopt's structures are sized for one adapter).
            tnlp_ = new detail::NmpcTnlp(*problem_);
            optimized_ = false;
            if (!sameStructure)
                previousInputs_.clear();
        }
    }

    NmpcSummary solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                      const std::vector<Eigen::VectorXd> *guess)
    {
        const auto start = std::chrono::steady_clock::now();
        validate(path, x0, guess);
        const unsigned int n = options_.horizon;
        const Eigen::Index nu = model_->getInputDimension();

        std::vector<Eigen::VectorXd> initial;
        NmpcSummary summary;
        if (guess != nullptr)
        {
            initial.assign(guess->begin(), guess->begin() + std::min<std::size_t>(guess->size(), n));
            const Eigen::VectorXd last = initial.back();
            initial.resize(n, last);
            summary.warmStarted = true;
        }
        else if (options_.initialGuess == NmpcOptions::InitialGuess::Previous && previousInputs_.size() == n)
        {
            initial = previousInputs_;
            summary.warmStarted = true;
        }
        else
            initial.assign(n, options_.inputReference);
        for (const Eigen::VectorXd &u : initial)
            if (u.size() != nu)
                throw Exception("NmpcSolver: initial inputs must have " + std::to_string(nu) + " entries, got " +
                                std::to_string(u.size()));
        problem_->setReferences(path, x0);
        problem_->projectInputs(initial);
        // A warm start simulates the states from the guessed inputs (a consistent, nearby point); the default
        // start puts the states on the references, which multiple shooting can start from although it
        // violates the dynamics.
        problem_->initialPoint(initial, !summary.warmStarted, tnlp_->startingPoint().data());
        tnlp_->reset();
        Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
        const bool multipliers = summary.warmStarted && options_.warmStartMultipliers && tnlp_->hasMultipliers();
        opts->SetNumericValue("mu_init", summary.warmStarted ? options_.warmStartBarrier : options_.initialBarrier);
        opts->SetStringValue("warm_start_init_point", multipliers ? "yes" : "no");

        Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
        try
        {
            const std::lock_guard<std::mutex> lock(mumpsMutex());
            status = optimized_ ? app_->ReOptimizeTNLP(tnlp_) : app_->OptimizeTNLP(tnlp_);
            optimized_ = true;
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("NmpcSolver: Ipopt threw: %s", e.what());
            optimized_ = false;
        }
        catch (...)
        {
            OMPL_ERROR("NmpcSolver: Ipopt threw an unknown exception");
            optimized_ = false;
        }
        summary.status = mapStatus(status);
        summary.message = statusText(status);
        summary.iterations = tnlp_->iterations();

        // The result: the final iterate's inputs if they are finite, else the initial guess; projected onto the
        // bounds and simulated from x0, so that states, J_nmpc and J_a are always defined and consistent.
        std::vector<Eigen::VectorXd> inputs;
        if (tnlp_->hasSolution())
        {
            inputs = problem_->extractInputs(tnlp_->solution().data());
            summary.constraintViolation = problem_->constraintViolation(tnlp_->solution().data());
        }
        const bool finite =
            !inputs.empty() && std::all_of(inputs.begin(), inputs.end(), [](const auto &u) { return allFinite(u); });
        if (!finite)
        {
            inputs = initial;
            if (summary.succeeded())
                summary.status = Status::NumericalError;
        }
        problem_->projectInputs(inputs);
        summary.states = problem_->simulate(inputs);
        summary.cost = problem_->cost(summary.states, inputs);
        summary.actuationCost = problem_->actuationCost(inputs);
        summary.inputs = std::move(inputs);
        if (!std::isfinite(summary.cost))
        {
            // Only a diverging simulation gets here (e.g. an unstable model): keep the flag and a defined value.
            summary.cost = std::numeric_limits<double>::max();
            if (summary.succeeded())
                summary.status = Status::NumericalError;
        }
        if (summary.succeeded())
            previousInputs_ = summary.inputs;
        summary.solveTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!summary.succeeded())
            OMPL_DEBUG("NmpcSolver: %s", summary.briefReport().c_str());
        return summary;
    }

    ~Impl()
    {
        const std::lock_guard<std::mutex> lock(mumpsMutex());
        app_ = nullptr;
        tnlp_ = nullptr;
    }

    void clearWarmStart() { previousInputs_.clear(); }

    const std::shared_ptr<const DynamicsModel> &model() const { return model_; }
    const NmpcOptions &options() const { return options_; }

private:
    void validate(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                  const std::vector<Eigen::VectorXd> *guess) const
    {
        if (path.empty())
            throw Exception("NmpcSolver: the path is empty (it needs at least 1 point)");
        for (std::size_t i = 0; i < path.size(); ++i)
            if (!path[i].allFinite())
                throw Exception("NmpcSolver: path point " + std::to_string(i) + " is not finite");
        const Eigen::Index nx = model_->getStateDimension();
        if (x0.size() != nx)
            throw Exception("NmpcSolver: the measured state must have " + std::to_string(nx) + " entries (model '" +
                            model_->getName() + "'), got " + std::to_string(x0.size()));
        if (!x0.allFinite())
            throw Exception("NmpcSolver: the measured state is not finite");
        if (guess != nullptr)
        {
            if (guess->empty())
                throw Exception("NmpcSolver: the initial guess of inputs is empty");
            for (std::size_t j = 0; j < guess->size(); ++j)
                if (!(*guess)[j].allFinite())
                    throw Exception("NmpcSolver: initial input " + std::to_string(j) + " is not finite");
        }
    }

    void applyIpoptOptions(const NmpcOptions &o)
    {
        Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
        bool ok = true;
        ok &= opts->SetIntegerValue("print_level", o.printLevel);
        ok &= opts->SetStringValue("sb", "yes");
        ok &= opts->SetNumericValue("tol", o.tolerance);
        ok &= opts->SetNumericValue("acceptable_tol", o.acceptableTolerance);
        ok &= opts->SetNumericValue("constr_viol_tol", o.constraintTolerance);
        ok &= opts->SetIntegerValue("max_iter", static_cast<int>(o.maxIterations));
        ok &= opts->SetStringValue("hessian_approximation",
                                   o.hessian == NmpcOptions::Hessian::LimitedMemory ? "limited-memory" : "exact");
        ok &= opts->SetStringValue("mu_strategy", o.adaptiveBarrier ? "adaptive" : "monotone");
        ok &= opts->SetStringValue("linear_solver", "mumps");
        // Measured on this problem (docs/nmpc.md): a smaller MUMPS workspace margin (Ipopt enlarges it when
        // MUMPS asks) and no forced iterative refinement step save about 20 % per iteration.
        ok &= opts->SetIntegerValue("mumps_mem_percent", 5);
        ok &= opts->SetIntegerValue("min_refinement_steps", 0);
        for (const auto &[name, value] : o.ipoptOptions)
            ok &= setIpoptOption(name, value);
        if (!ok)
            throw Exception("NmpcSolver: Ipopt rejected an option (see the message above)");
    }

    bool setIpoptOption(const std::string &name, const std::string &value)
    {
        Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app_->RegOptions()->GetOption(name);
        if (!Ipopt::IsValid(option))
            throw Exception("NmpcSolver: unknown Ipopt option '" + name + "'");
        Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
        std::istringstream in(value);
        bool ok = false;
        switch (option->Type())
        {
            case Ipopt::OT_Number:
            {
                double v = 0.0;
                ok = static_cast<bool>(in >> v) && in.eof() && opts->SetNumericValue(name, v);
                break;
            }
            case Ipopt::OT_Integer:
            {
                long v = 0;
                ok = static_cast<bool>(in >> v) && in.eof() && opts->SetIntegerValue(name, static_cast<int>(v));
                break;
            }
            default:
                ok = opts->SetStringValue(name, value);
        }
        if (!ok)
            throw Exception("NmpcSolver: invalid value '" + value + "' for Ipopt option '" + name + "'");
        return true;
    }

    std::shared_ptr<const DynamicsModel> model_;
    NmpcOptions options_;
    std::unique_ptr<detail::NmpcProblem> problem_;
    Ipopt::SmartPtr<detail::NmpcTnlp> tnlp_;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
    bool optimized_{false};
    std::vector<Eigen::VectorXd> previousInputs_;
};

errt::NmpcSolver::NmpcSolver(std::shared_ptr<const DynamicsModel> model, const NmpcOptions &options)
    : impl_(std::make_unique<Impl>(std::move(model), options))
{
}

errt::NmpcSolver::~NmpcSolver() = default;

const std::shared_ptr<const errt::DynamicsModel> &errt::NmpcSolver::getModel() const
{
    return impl_->model();
}

const errt::NmpcOptions &errt::NmpcSolver::getOptions() const
{
    return impl_->options();
}

void errt::NmpcSolver::setOptions(const NmpcOptions &options)
{
    impl_->setOptions(options);
}

errt::NmpcSummary errt::NmpcSolver::solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0)
{
    return impl_->solve(path, x0, nullptr);
}

errt::NmpcSummary errt::NmpcSolver::solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                                          const std::vector<Eigen::VectorXd> &initialInputs)
{
    return impl_->solve(path, x0, &initialInputs);
}

void errt::NmpcSolver::clearWarmStart()
{
    impl_->clearWarmStart();
}
