#include <errt/nmpc/NmpcSolver.h>

#include <errt/Exception.h>
#include <errt/nmpc/IpoptOptionError.h>

#include "MultipleShootingProblem.h"
#include "common/MessageText.h"
#include "SingleShootingProblem.h"
#include "IpoptLinearSolver.h"
#include "NmpcTnlp.h"

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>

#include <ompl/util/Console.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <thread>
#include <cmath>
#include <limits>
#include <mutex>
#include <locale>
#include <sstream>

namespace
{
    using Status = errt::NmpcSummary::Status;

    /** The values Ipopt accepts for @p o, from its registry: "a number > 0", "an integer in [0, 12]", "one of yes, no".
     */
    std::string acceptedValues(const Ipopt::RegisteredOption &o)
    {
        std::string out;
        if (o.Type() == Ipopt::OT_String)
        {
            out = "one of";
            const char *separator = " ";
            for (const Ipopt::RegisteredOption::string_entry &e : o.GetValidStrings())
            {
                out += separator + e.value_;
                separator = ", ";
            }
            return out;
        }
        const bool number = o.Type() == Ipopt::OT_Number;
        // Only the bounds that are registered are read: Ipopt leaves the others (and their strictness) uninitialised.
        // An integer option is an int, whatever Ipopt registered.
        const bool hasLower = o.HasLower(), hasUpper = o.HasUpper() || !number;
        const std::string lower = !hasLower ? ""
                                  : number  ? errt::detail::numberText(o.LowerNumber())
                                            : std::to_string(o.LowerInteger());
        const std::string upper =
            !hasUpper ? ""
            : number  ? errt::detail::numberText(o.UpperNumber())
                      : std::to_string(o.HasUpper() ? o.UpperInteger() : std::numeric_limits<int>::max());
        const bool lowerStrict = number && hasLower && o.LowerStrict();
        const bool upperStrict = number && o.HasUpper() && o.UpperStrict();
        out = number ? "a number" : "an integer";
        if (hasLower && hasUpper)
            out += std::string(" in ") + (lowerStrict ? "(" : "[") + lower + ", " + upper + (upperStrict ? ")" : "]");
        else if (hasLower)
            out += (lowerStrict ? " > " : " >= ") + lower;
        else if (hasUpper)
            out += (upperStrict ? " < " : " <= ") + upper;
        return out;
    }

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
    /**
     * The calling thread's number: 1, 2, ... in the order threads first ask, never given twice in the process (unlike
     * std::thread::id, which a later thread may reuse). Process-wide by nature, as Ipopt's thread-local tags are.
     */
    std::uint64_t threadNumber()
    {
        static std::atomic<std::uint64_t> last{0};
        thread_local const std::uint64_t number = ++last;
        return number;
    }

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
        // The lock is made before the first solver is complete, so it is destroyed after every solver, static
        // ones included (statics are destroyed in the reverse order of their construction).
        (void)mumpsMutex();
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
            options.linearSolver != o.linearSolver || !same(options.stateWeights, o.stateWeights) ||
            !same(options.inputWeights, o.inputWeights) || !same(options.inputRateWeights, o.inputRateWeights) ||
            !same(options.inputReference, o.inputReference) ||
            !same(options.getPreviousInput(), o.getPreviousInput()) ||
            !same(options.inputLowerBounds, o.inputLowerBounds) || !same(options.inputUpperBounds, o.inputUpperBounds);
        const bool sameStructure = problem_ && options.horizon == options_.horizon;
        // Ipopt builds its algorithm (barrier update, linear solver, scaling, ...) from the options at OptimizeTNLP;
        // ReOptimizeTNLP keeps it (it re-reads only what the algorithm's parts read at each solve: tolerances, the
        // iteration limit, the print level). The barrier update and the extra options may choose parts: they need a
        // fresh OptimizeTNLP (the Hessian and the linear solver rebuild the problem anyway).
        const bool newAlgorithm =
            rebuild || options.adaptiveBarrier != o.adaptiveBarrier || options.ipoptOptions != o.ipoptOptions;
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
        if (newAlgorithm)
            optimized_ = false;
    }

    NmpcSummary solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                      const std::vector<Eigen::VectorXd> *guess, bool fromDefaultStart = false)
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
        else if (!fromDefaultStart && options_.initialGuess == NmpcOptions::InitialGuess::Previous &&
                 previousInputs_.size() == n)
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
            // Only MUMPS needs the process-wide lock; the frontal solver is reentrant (docs/nmpc.md, Threads).
            // A fresh OptimizeTNLP also destroys the previous algorithm, and with it a MUMPS instance it used.
            std::unique_lock<std::mutex> lock(mumpsMutex(), std::defer_lock);
            const bool mumps = options_.linearSolver == NmpcOptions::LinearSolver::Mumps;
            if (mumps || (!optimized_ && algorithmUsesMumps_))
                lock.lock();
            algorithmUsesMumps_ = algorithmUsesMumps_ || mumps;  // until the call returns
            status = optimized_ ? app_->ReOptimizeTNLP(tnlp_) : app_->OptimizeTNLP(tnlp_);
            optimized_ = true;
            algorithmUsesMumps_ = mumps;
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
        if (summary.succeeded() && !fromDefaultStart)
        {
            previousInputs_ = summary.inputs;
            tnlp_->keepMultipliers();
        }
        summary.solveTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!summary.succeeded())
            OMPL_DEBUG("NmpcSolver: %s", summary.briefReport().c_str());
        return summary;
    }

    ~Impl()
    {
        helpers_.clear();  // joins the helper threads (each destroys its own solver)
        const std::lock_guard<std::mutex> lock(mumpsMutex());
        app_ = nullptr;
        tnlp_ = nullptr;
    }

    std::vector<NmpcSummary> solveAll(const std::vector<const std::vector<Eigen::Vector3d> *> &paths,
                                      const Eigen::VectorXd &x0)
    {
        for (std::size_t i = 0; i < paths.size(); ++i)
        {
            if (paths[i] == nullptr)
                throw Exception("NmpcSolver: path " + std::to_string(i) + " of solveAll() is null");
            validate(*paths[i], x0, nullptr);
        }
        std::vector<NmpcSummary> results(paths.size());
        // The machine's threads, at most: on one core the solves of a round run one after the other.
        const unsigned int threads = std::min(parallelism(), std::max(1u, std::thread::hardware_concurrency()));
        if (threads <= 1 || paths.size() <= 1)
        {
            for (std::size_t i = 0; i < paths.size(); ++i)
                results[i] = solve(*paths[i], x0, nullptr, true);
            return results;
        }
        const std::size_t helpers = std::min<std::size_t>(threads - 1, paths.size() - 1);
        while (helpers_.size() < helpers)
            helpers_.push_back(std::make_unique<Helper>(model_));
        std::atomic<std::size_t> next{0};
        const std::function<void(Impl &)> work = [&](Impl &impl) {
            for (std::size_t i = next++; i < paths.size(); i = next++)
                results[i] = impl.solve(*paths[i], x0, nullptr, true);
        };
        // Once a helper runs, this frame (results, next, paths) must outlive its work: an exception here (e.g. no
        // memory for the next helper's copy of the options) ends the work at the next path and waits for the
        // helpers that started before it is rethrown.
        std::exception_ptr error;
        std::size_t started = 0;
        try
        {
            for (; started < helpers; ++started)
                helpers_[started]->start(options_, work);
            work(*this);
        }
        catch (...)
        {
            error = std::current_exception();
            next = paths.size();
        }
        for (std::size_t h = 0; h < started; ++h)
        {
            std::exception_ptr e = helpers_[h]->wait();
            if (e && !error)
                error = e;
        }
        if (error)
            std::rethrow_exception(error);
        return results;
    }

    void clearWarmStart() { previousInputs_.clear(); }

    unsigned int parallelism() const
    {
        // Not the machine's threads: the evaluator's rounds (and so which candidates it solves) follow the options.
        if (options_.linearSolver != NmpcOptions::LinearSolver::Frontal)
            return 1;
        return std::max(1u, options_.threads);
    }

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

    /** All of @p o's Ipopt options, or none: on a rejected one the previous options are restored. */
    void applyIpoptOptions(const NmpcOptions &o)
    {
        try
        {
            setIpoptOptions(o);
        }
        catch (...)
        {
            if (problem_)
                setIpoptOptions(options_);  // the options of the last successful setOptions()
            throw;
        }
    }

    void setIpoptOptions(const NmpcOptions &o)
    {
        Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
        opts->clear();  // an extra option of an earlier setOptions() must not outlive it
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
        if (o.linearSolver == NmpcOptions::LinearSolver::Frontal)
        {
            if (!detail::registerFrontalSolverWithIpopt())
                throw Exception(
                    "NmpcSolver: this Ipopt cannot take the frontal linear solver (no linear solver "
                    "loader); use NmpcOptions::LinearSolver::Mumps");
            // Ipopt's MA27 interface with errt's FrontalLdlt behind it (src/nmpc/IpoptLinearSolver.h). The sizes
            // estimated by the analysis are used as they are (Ipopt enlarges them when asked).
            ok &= opts->SetStringValue("linear_solver", "ma27");
            ok &= opts->SetStringValue("linear_system_scaling", "none");
            ok &= opts->SetNumericValue("ma27_la_init_factor", 1.0);
            ok &= opts->SetNumericValue("ma27_liw_init_factor", 1.0);
        }
        else
        {
            ok &= opts->SetStringValue("linear_solver", "mumps");
            // Measured on this problem (docs/nmpc.md): a smaller MUMPS workspace margin (Ipopt enlarges it when
            // MUMPS asks) saves about 20 % per iteration.
            ok &= opts->SetIntegerValue("mumps_mem_percent", 5);
        }
        // No forced iterative refinement step (measured: 12 % per iteration); Ipopt still refines when the
        // residual asks for it.
        ok &= opts->SetIntegerValue("min_refinement_steps", 0);
        for (const auto &[name, value] : o.ipoptOptions)
        {
            // Set at every solve from NmpcOptions (initialBarrier, warmStartBarrier, warmStartMultipliers).
            if (name == "mu_init" || name == "warm_start_init_point")
                throw IpoptOptionError(
                    name, "NmpcSolver: Ipopt option '" + name +
                              "' is set at every solve; use NmpcOptions::initialBarrier / warmStartBarrier / "
                              "warmStartMultipliers (YAML solver.initial_barrier, warm_start_barrier, "
                              "warm_start_multipliers)");
            // The linear solver decides the MUMPS lock and the parallel solves: only through NmpcOptions.
            if (name == "linear_solver")
                throw IpoptOptionError(name,
                                       "NmpcSolver: Ipopt option 'linear_solver' is set from "
                                       "NmpcOptions::linearSolver (Frontal or Mumps)");
            ok &= setIpoptOption(name, value);
        }
        if (!ok)
            throw Exception("NmpcSolver: Ipopt rejected an option (see the message above)");
    }

    bool setIpoptOption(const std::string &name, const std::string &value)
    {
        Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app_->RegOptions()->GetOption(name);
        if (!Ipopt::IsValid(option))
            throw IpoptOptionError(name, "NmpcSolver: unknown Ipopt option '" + name + "'");
        Ipopt::SmartPtr<Ipopt::OptionsList> opts = app_->Options();
        std::istringstream in(value);
        in.imbue(std::locale::classic());  // "0.5" whatever the process's locale
        // The value is checked against Ipopt's registry first: Ipopt's own message on a refused value goes to
        // stdout (into `errt nmpc --json`'s output), and says less.
        bool ok = false;
        switch (option->Type())
        {
            case Ipopt::OT_Number:
            {
                double v = 0.0;
                ok = static_cast<bool>(in >> v) && in.eof() && option->IsValidNumberSetting(v) &&
                     opts->SetNumericValue(name, v);
                break;
            }
            case Ipopt::OT_Integer:
            {
                long v = 0;
                ok = static_cast<bool>(in >> v) && in.eof() && v >= std::numeric_limits<int>::min() &&
                     v <= std::numeric_limits<int>::max() && option->IsValidIntegerSetting(static_cast<int>(v)) &&
                     opts->SetIntegerValue(name, static_cast<int>(v));
                break;
            }
            default:
                ok = option->IsValidStringSetting(value) && opts->SetStringValue(name, value);
        }
        if (!ok)
            throw IpoptOptionError(name, "NmpcSolver: invalid value '" + value + "' for Ipopt option '" + name + "' (" +
                                             acceptedValues(*option) + ")");
        return true;
    }

    /**
     * A helper solver on its own persistent thread: the solver is created, used and destroyed on that thread
     * (Ipopt 3.11 tags its objects from a thread-local counter, so an application must stay on one thread).
     */
    class Helper
    {
    public:
        explicit Helper(std::shared_ptr<const DynamicsModel> model)
        {
            thread_ = std::thread([this, model = std::move(model)] { run(model); });
        }

        ~Helper()
        {
            {
                const std::lock_guard<std::mutex> lock(mutex_);
                stop_ = true;
            }
            wake_.notify_all();
            thread_.join();
        }

        /** Run @p work on the helper's solver (with @p options) on the helper thread. */
        void start(const NmpcOptions &options, const std::function<void(Impl &)> &work)
        {
            {
                const std::lock_guard<std::mutex> lock(mutex_);
                options_ = options;  // may throw (copies): then the helper stays idle
                work_ = work;
                busy_ = true;
                error_ = nullptr;
            }
            wake_.notify_all();
        }

        /** Wait for the work given to start(); its exception, if any. */
        std::exception_ptr wait()
        {
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, [this] { return !busy_; });
            return error_;
        }

    private:
        void run(const std::shared_ptr<const DynamicsModel> &model)
        {
            std::unique_ptr<Impl> impl;
            std::unique_lock<std::mutex> lock(mutex_);
            while (true)
            {
                wake_.wait(lock, [this] { return stop_ || busy_; });
                if (stop_)
                    break;
                std::exception_ptr error;
                NmpcOptions options;
                std::function<void(Impl &)> work;
                try
                {
                    options = options_;  // a copy: an exception goes back to wait(), not to std::terminate
                    work = std::move(work_);
                }
                catch (...)
                {
                    error = std::current_exception();
                }
                lock.unlock();
                if (!error)
                {
                    try
                    {
                        if (!impl)
                            impl = std::make_unique<Impl>(model, options);
                        else
                            impl->setOptions(options);  // rebuilds only what changed
                        work(*impl);
                    }
                    catch (...)
                    {
                        error = std::current_exception();
                    }
                }
                lock.lock();
                error_ = error;
                busy_ = false;
                done_.notify_all();
            }
            lock.unlock();
            impl.reset();
        }

        std::thread thread_;
        std::mutex mutex_;
        std::condition_variable wake_, done_;
        bool stop_{false}, busy_{false};
        NmpcOptions options_;
        std::function<void(Impl &)> work_;
        std::exception_ptr error_;
    };

    std::shared_ptr<const DynamicsModel> model_;
    std::vector<std::unique_ptr<Helper>> helpers_;
    NmpcOptions options_;
    std::unique_ptr<detail::NmpcProblem> problem_;
    Ipopt::SmartPtr<detail::NmpcTnlp> tnlp_;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
    bool optimized_{false};
    bool algorithmUsesMumps_{false};  // Ipopt's current algorithm holds a MUMPS instance
    std::vector<Eigen::VectorXd> previousInputs_;
};

errt::NmpcSolver::NmpcSolver(std::shared_ptr<const DynamicsModel> model, const NmpcOptions &options)
    : impl_(std::make_unique<Impl>(std::move(model), options)), thread_(threadNumber())
{
}

bool errt::NmpcSolver::isOnItsThread() const
{
    return threadNumber() == thread_;
}

void errt::NmpcSolver::checkThread(const char *what) const
{
    if (!isOnItsThread())
        throw Exception(std::string("NmpcSolver::") + what +
                        ": called on another thread than the one that made the solver (Ipopt 3.11 keeps per-thread "
                        "state): make one solver per thread");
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
    checkThread("setOptions");
    impl_->setOptions(options);
}

errt::NmpcSummary errt::NmpcSolver::solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0)
{
    checkThread("solve");
    return impl_->solve(path, x0, nullptr);
}

errt::NmpcSummary errt::NmpcSolver::solve(const std::vector<Eigen::Vector3d> &path, const Eigen::VectorXd &x0,
                                          const std::vector<Eigen::VectorXd> &initialInputs)
{
    checkThread("solve");
    return impl_->solve(path, x0, &initialInputs);
}

std::vector<errt::NmpcSummary> errt::NmpcSolver::solveAll(
    const std::vector<const std::vector<Eigen::Vector3d> *> &paths, const Eigen::VectorXd &x0)
{
    checkThread("solveAll");
    return impl_->solveAll(paths, x0);
}

unsigned int errt::NmpcSolver::getParallelism() const
{
    return impl_->parallelism();
}

void errt::NmpcSolver::clearWarmStart()
{
    impl_->clearWarmStart();
}
