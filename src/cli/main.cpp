#include "CliError.h"
#include "ClosestName.h"
#include "Commands.h"

#include <errt/Exception.h>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace
{
    /** The commands the parse reached, from `errt` down to the deepest one. */
    std::vector<const CLI::App *> parsedCommands(const CLI::App &app)
    {
        std::vector<const CLI::App *> chain{&app};
        while (!chain.back()->get_subcommands().empty())
            chain.push_back(chain.back()->get_subcommands().front());
        return chain;
    }

    /** The full name ("errt world import") of the command at @p level of @p chain (parsedCommands()). */
    std::string commandName(const std::vector<const CLI::App *> &chain, std::size_t level)
    {
        std::string name = "errt";
        for (std::size_t k = 1; k <= level; ++k)
            name += " " + chain[k]->get_name();
        return name;
    }

    /** "unknown command 'foo' for 'errt world'; expected one of: ..." when the deepest command parsed has
     *  subcommands and the first argument it did not take is not an option; empty otherwise. */
    std::string unknownCommand(const CLI::App &app)
    {
        const std::vector<const CLI::App *> chain = parsedCommands(app);
        const CLI::App &deepest = *chain.back();
        const std::vector<std::string> rest = deepest.remaining();
        const auto commands = deepest.get_subcommands([](const CLI::App *) { return true; });
        if (rest.empty() || commands.empty() || rest.front().empty() || rest.front()[0] == '-')
            return {};
        std::string names;
        for (const CLI::App *c : commands)
            names += (names.empty() ? "" : ", ") + c->get_name();
        return "unknown command '" + rest.front() + "' for '" + commandName(chain, chain.size() - 1) +
               "'; expected one of: " + names;
    }

    /**
     * "unknown option '--voids' for 'errt explore'" (with the nearest long option's name when it looks like a
     * misspelling) for the first argument that a command of the parse did not take and that is an option, not a
     * negative number; the deepest command first; none on a command line with `--`. Empty when there is none. CLI11
     * said "A subcommand is required" for `errt -x`, and listed the arguments it did not expect in reverse order
     * ("3 --voids").
     */
    std::string unknownOption(const CLI::App &app, int argc, char **argv)
    {
        // After `--`, CLI11 may hand the rest back to a parent command, which reads it as options again: its own
        // message is the right one then.
        for (int i = 1; i < argc; ++i)
            if (std::string(argv[i]) == "--")
                return {};
        const std::vector<const CLI::App *> chain = parsedCommands(app);
        for (std::size_t level = chain.size(); level-- > 0;)
        {
            const CLI::App &command = *chain[level];
            for (const std::string &arg : command.remaining())
            {
                if (arg.size() < 2 || arg[0] != '-' || std::isdigit(static_cast<unsigned char>(arg[1])) ||
                    arg[1] == '.')
                    continue;
                const std::string name = arg.substr(0, arg.find('='));
                // Long options only: a one-letter option is no misspelling of another ('-x' is not '-h').
                std::vector<std::string> known;
                for (const CLI::Option *option : command.get_options())
                    for (const std::string &l : option->get_lnames())
                        known.push_back("--" + l);
                const std::string closest = name.rfind("--", 0) == 0 ? errt::cli::closestName(name, known) : "";
                return "unknown option '" + name + "' for '" + commandName(chain, level) + "'" +
                       (closest.empty() ? "" : " (did you mean '" + closest + "'?)");
            }
        }
        return {};
    }

    /**
     * Empty, or why an option that takes a value was given none: an empty value, or a flag of the same command in its
     * place (`--out --no-plots`), which CLI11 takes as the value: a folder named `--no-plots` was made, the flag lost.
     * Negative numbers (`--start -1 2 3`) are values. Runs before the parse, whose callbacks run the commands.
     */
    std::string missingValue(const CLI::App &app, int argc, char **argv)
    {
        const CLI::App *command = &app;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            if (arg == "--")
                break;
            if (arg.empty() || arg[0] != '-')
            {
                for (const CLI::App *sub :
                     command->get_subcommands([&](const CLI::App *c) { return c->check_name(arg); }))
                    command = sub;
                continue;
            }
            const std::size_t equals = arg.find('=');
            const std::string name = arg.substr(0, equals);
            const CLI::Option *option = command->get_option_no_throw(name);
            if (option == nullptr || option->get_items_expected_min() <= 0)
                continue;
            if (equals != std::string::npos)
            {
                if (equals + 1 == arg.size())
                    return name + ": empty value";
                continue;
            }
            // Nothing after it: CLI11 said "1 required FLOAT missing" for `--state`, which takes 8.
            if (i + 1 >= argc)
            {
                const int wanted = option->get_items_expected_min();
                return name + ": expected " + (wanted == 1 ? "a value" : std::to_string(wanted) + " values") +
                       ", got none";
            }
            // The first value only: for too few of several (`--start 1 2 --out F`), CLI11's count is clearer.
            const std::string value = argv[i + 1];
            if (value.empty())
                return name + ": empty value";
            const std::string valueName = value.substr(0, value.find('='));
            if (value.size() > 1 && value[0] == '-' && command->get_option_no_throw(valueName) != nullptr)
                return name + ": expected a value, got the option " + valueName +
                       " (a value that starts with '-' goes after '=': " + name + "=VALUE)";
        }
        return {};
    }

    /**
     * @p status, or 1 with an error when what went to standard output (e.g. `errt plan --json > plan.json`, or the
     * help) did not arrive.
     */
    int withStandardOutput(int status)
    {
        errno = 0;
        std::cout.flush();
        if (std::cout)
            return status;
        const int error = errno;
        std::cerr << "errt: error: cannot write to standard output" << (error != 0 ? ": " : "")
                  << (error != 0 ? std::strerror(error) : "") << std::endl;
        return 1;
    }

    /** The help of @p app and of every command below it, each under its full name (CLI11's own --help-all
     *  shows one level of subcommands without their options). */
    void printAllHelp(const CLI::App &app, const std::string &parents)
    {
        const std::string name = parents.empty() ? app.get_name() : parents + " " + app.get_name();
        // The formatter, not App::help(), which would hand over to the subcommand on the command line.
        std::cout << (parents.empty() ? "" : "\n== " + name + " ==\n")
                  << app.get_formatter()->make_help(&app, name, CLI::AppFormatMode::Normal);
        for (const CLI::App *sub : app.get_subcommands([](const CLI::App *) { return true; }))
            printAllHelp(*sub, name);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"errt: Exploration-RRT planning, missions and benchmarks"};
    app.name("errt");  // in usage lines and the help, whatever the path it was started by
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Show help for every subcommand");
    app.set_version_flag("--version", std::string("errt ") + ERRT_VERSION);
    errt::cli::registerWorldCommand(app);
    errt::cli::registerNmpcCommand(app);
    errt::cli::registerPlanCommand(app);
    errt::cli::registerExploreCommand(app);
    errt::cli::registerBenchCommand(app);

    try
    {
        const std::string missing = missingValue(app, argc, argv);
        if (!missing.empty())
        {
            std::cerr << "errt: error: " << missing << " (see --help)" << std::endl;
            return 2;
        }
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &e)
    {
        return withStandardOutput(app.exit(e));
    }
    catch (const CLI::CallForAllHelp &)
    {
        printAllHelp(app, "");
        return withStandardOutput(0);
    }
    catch (const CLI::CallForVersion &e)
    {
        return withStandardOutput(app.exit(e));
    }
    catch (const CLI::ParseError &e)
    {
        std::string unknown = unknownCommand(app);
        if (unknown.empty())
            unknown = unknownOption(app, argc, argv);
        std::cerr << "errt: error: " << (unknown.empty() ? std::string(e.what()) : unknown) << " (see --help)"
                  << std::endl;
        return 2;
    }
    catch (const errt::cli::CliError &e)
    {
        std::cerr << "errt: error: " << e.what() << std::endl;
        if (e.signal() != 0)
        {
            // Stopped by a signal: end by it (the shell sees an interrupted command, not an exit status).
            std::cout.flush();
            std::signal(e.signal(), SIG_DFL);
            std::raise(e.signal());
        }
        return e.exitStatus();
    }
    catch (const std::exception &e)
    {
        std::cerr << "errt: error: " << e.what() << std::endl;
        return 1;
    }
    return withStandardOutput(0);
}
