#include "YamlFields.h"

#include "ClosestName.h"
#include "CliError.h"
#include "TextFile.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
    /** Receives a document's parse events and keeps where the document starts. */
    class DocumentStart : public YAML::EventHandler
    {
    public:
        YAML::Mark mark;

        void OnDocumentStart(const YAML::Mark &m) override { mark = m; }
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
        void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t, const std::string &) override {}
        void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                             YAML::EmitterStyle::value) override
        {
        }
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
    };

    /** Whether @p line starts with the marker @p marker ("---" or "...") at column 0, followed by a blank or its end.
     */
    bool startsWithMarker(const std::string &line, const char *marker)
    {
        return line.compare(0, 3, marker) == 0 &&
               (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
    }

    /**
     * Whether the line @p line (0-based) of @p text starts a YAML document: it starts with `---`, or the last line
     * before it that is neither blank nor a comment ends a document (`...`) or is a directive (`%`). The lines are
     * found by their line feeds (the parser's byte offsets differ after a byte order mark or in UTF-16); a line
     * outside the text starts none.
     */
    bool startsADocument(const std::string &text, int line)
    {
        std::istringstream lines(text);
        std::string current, last;
        for (int k = 0; std::getline(lines, current); ++k)
        {
            if (k == 0 && current.compare(0, 3, "\xEF\xBB\xBF") == 0)  // a UTF-8 byte order mark
                current.erase(0, 3);
            if (!current.empty() && current.back() == '\r')
                current.pop_back();
            if (k == line)
                return startsWithMarker(current, "---") || startsWithMarker(last, "...") ||
                       (!last.empty() && last[0] == '%');
            const std::size_t first = current.find_first_not_of(" \t");
            if (first != std::string::npos && current[first] != '#')
                last = current;
        }
        return false;
    }

    /**
     * A CliError when @p text holds more than its first YAML document, which YAML::Load reads alone: a second
     * document (after `---`, a directive or `...`), or content the parser could not place in the first (e.g. a
     * line indented less than the first one). The parser is asked for two documents, never more: yaml-cpp 0.7's
     * YAML::LoadAll loops without end on some malformed input, where each call returns an empty document without
     * consuming anything.
     */
    void rejectMoreThanOneDocument(const std::string &text, const std::string &source)
    {
        std::istringstream in(text);
        YAML::Parser parser(in);
        DocumentStart first, second;
        if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second))
            return;
        const std::string where = source + ":" + std::to_string(second.mark.line + 1) + ": ";
        if (startsADocument(text, second.mark.line))
            throw errt::cli::CliError(where +
                                      "a second YAML document starts here; the file must hold one (only the first "
                                      "would be read)");
        throw errt::cli::CliError(where +
                                  "invalid YAML: content after the end of the document (check its "
                                  "indentation)");
    }
}  // namespace

std::string errt::cli::yamlUnknownKey(const std::string &source, const std::string &key, const YAML::Node &node,
                                      const std::vector<std::string> &known)
{
    const std::string bare = key.substr(key.find_last_of('.') + 1);
    std::string list;
    for (const std::string &k : known)
        list += (list.empty() ? "" : ", ") + k;
    const std::string closest = closestName(bare, known);
    return yamlWhere(source, key, node) + " is unknown" +
           (closest.empty() ? "" : " (did you mean '" + closest + "'?)") + "; known keys: " + list;
}

std::string errt::cli::yamlWhere(const std::string &source, const std::string &key, const YAML::Node &node)
{
    std::ostringstream out;
    out << source;
    if (!node.Mark().is_null())
        out << ":" << node.Mark().line + 1;
    out << ": key '" << key << "'";
    return out.str();
}

double errt::cli::yamlNumber(const std::string &source, const std::string &key, const YAML::Node &node)
{
    if (!node.IsScalar())
        throw CliError(yamlWhere(source, key, node) + ": expected a number");
    double value = 0.0;
    try
    {
        value = node.as<double>();
    }
    catch (const YAML::Exception &)
    {
        throw CliError(yamlWhere(source, key, node) + ": expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value))
        throw CliError(yamlWhere(source, key, node) + ": expected a finite number, got '" + node.Scalar() + "'");
    return value;
}

std::string errt::cli::yamlText(const std::string &source, const std::string &key, const YAML::Node &node)
{
    if (!node.IsScalar())
        throw CliError(yamlWhere(source, key, node) + ": expected a text");
    return node.Scalar();
}

std::string errt::cli::yamlKey(const std::string &source, const YAML::Node &key)
{
    if (!key.IsScalar())
        throw CliError(source + (key.Mark().is_null() ? "" : ":" + std::to_string(key.Mark().line + 1)) + ": " +
                       (key.IsNull() ? "an empty (null) key" : "a key must be plain text, not a list or a map"));
    return key.Scalar();
}

unsigned long long errt::cli::yamlInteger(const std::string &source, const std::string &key, const YAML::Node &node,
                                          unsigned long long max, unsigned long long min)
{
    if (!node.IsScalar())
        throw CliError(yamlWhere(source, key, node) + ": expected an integer");
    // Decimal digits with an optional sign, as the command line reads them: yaml-cpp alone reads 010 as octal 8
    // and 0x10 as 16.
    const std::string &text = node.Scalar();
    const bool negative = !text.empty() && text[0] == '-';
    const std::size_t skip = !text.empty() && (text[0] == '+' || negative) ? 1 : 0;
    unsigned long long magnitude = 0;
    const auto [end, ec] = std::from_chars(text.data() + skip, text.data() + text.size(), magnitude);
    if (text.size() == skip || end != text.data() + text.size() || ec == std::errc::invalid_argument ||
        (skip == 1 && (text[1] == '-' || text[1] == '+')))
        throw CliError(yamlWhere(source, key, node) + ": expected an integer, got '" + text + "'");
    if (negative && magnitude != 0)
        throw CliError(yamlWhere(source, key, node) + ": " + text +
                       " is too small; expected an integer >= " + std::to_string(min));
    if (ec == std::errc::result_out_of_range || magnitude > max)
        throw CliError(yamlWhere(source, key, node) + ": " + text + " is too large (at most " + std::to_string(max) +
                       ")");
    if (magnitude < min)
        throw CliError(yamlWhere(source, key, node) + ": " + text +
                       " is too small; expected an integer >= " + std::to_string(min));
    return magnitude;
}

bool errt::cli::yamlBoolean(const std::string &source, const std::string &key, const YAML::Node &node)
{
    try
    {
        if (node.IsScalar())
            return node.as<bool>();
    }
    catch (const YAML::Exception &)
    {
    }
    throw CliError(yamlWhere(source, key, node) + ": expected true or false");
}

Eigen::Vector3d errt::cli::yamlVector3(const std::string &source, const std::string &key, const YAML::Node &node)
{
    if (node.IsScalar())
        return Eigen::Vector3d::Constant(yamlNumber(source, key, node));
    if (!node.IsSequence() || node.size() != 3)
        throw CliError(yamlWhere(source, key, node) + ": expected a list of 3 numbers or one number");
    return yamlVector(source, key, node, 3);
}

Eigen::VectorXd errt::cli::yamlVector(const std::string &source, const std::string &key, const YAML::Node &node,
                                      std::size_t size)
{
    if (!node.IsSequence() || node.size() != size)
        throw CliError(yamlWhere(source, key, node) + ": expected a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (std::size_t i = 0; i < size; ++i)
        v[static_cast<Eigen::Index>(i)] = yamlNumber(source, key + "[" + std::to_string(i) + "]", node[i]);
    return v;
}

double errt::cli::yamlRadians(double degrees)
{
    return degrees * 3.14159265358979323846 / 180.0;
}

double errt::cli::yamlDegrees(double radians)
{
    const double product = radians * 180.0 / 3.14159265358979323846;
    // Two roundings each way: the nearest double to the product need not map back to radians, and several
    // neighbours may. Of those that do, the one with the shortest text (60, not 59.99999999999999).
    std::vector<double> candidates;
    double below = product, above = product;
    for (int step = 0; step <= 8; ++step)
    {
        candidates.push_back(below);
        candidates.push_back(above);
        below = std::nextafter(below, -std::numeric_limits<double>::infinity());
        above = std::nextafter(above, std::numeric_limits<double>::infinity());
    }
    for (int digits = 1; digits <= 17; ++digits)
    {
        std::ostringstream rounded;
        rounded.precision(digits);
        rounded << product;
        candidates.push_back(std::stod(rounded.str()));
    }
    double best = product;
    std::size_t bestLength = std::numeric_limits<std::size_t>::max();
    for (const double c : candidates)
    {
        const std::size_t length = yamlNumberText(c).size();
        if (yamlRadians(c) == radians && length < bestLength)
        {
            best = c;
            bestLength = length;
        }
    }
    return best;
}

std::string errt::cli::yamlNumberText(double v)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string errt::cli::yamlChoice(const std::string &source, const std::string &key, const YAML::Node &node,
                                  const std::vector<std::string> &allowed)
{
    if (node.IsScalar() && std::find(allowed.begin(), allowed.end(), node.Scalar()) != allowed.end())
        return node.Scalar();
    std::string list;
    for (const std::string &a : allowed)
        list += (list.empty() ? "" : ", ") + a;
    throw CliError(yamlWhere(source, key, node) + ": expected one of " + list +
                   (node.IsScalar() ? ", got '" + node.Scalar() + "'" : ""));
}

void errt::cli::yamlRejectDuplicateKeys(const YAML::Node &node, const std::string &source, const std::string &what)
{
    if (!node.IsMap())
        return;
    std::map<std::string, YAML::Node> seen;
    for (const auto &entry : node)
    {
        const std::string key = yamlKey(source, entry.first);
        const auto [it, inserted] = seen.emplace(key, entry.first);
        if (inserted)
            continue;
        std::string first;
        if (!it->second.Mark().is_null())
            first = " (first at line " + std::to_string(it->second.Mark().line + 1) + ")";
        throw CliError(yamlWhere(source, what.empty() ? key : what + "." + key, entry.first) + " is given twice" +
                       first);
    }
}

void errt::cli::yamlRequireValue(const std::string &source, const std::string &key, const YAML::Node &keyNode,
                                 const YAML::Node &value)
{
    // The mark of an empty value is the parser's next token: the next key's line, or past the end of the file.
    if (value.IsNull())
        throw CliError(yamlWhere(source, key, keyNode) + ": has no value");
}

void errt::cli::yamlParseMap(const YAML::Node &node, const std::string &source, const std::string &what,
                             const YamlHandlers &handlers, const std::set<std::string> &mayBeEmpty)
{
    if (node.IsNull())
        return;
    if (!node.IsMap())
    {
        // A section's line; the top level of a file is the whole file.
        const bool line = !what.empty() && !node.Mark().is_null();
        throw CliError(source + (line ? ":" + std::to_string(node.Mark().line + 1) : "") + ": " +
                       (what.empty() ? "the configuration" : "'" + what + "'") + " must be a map of keys to values");
    }
    yamlRejectDuplicateKeys(node, source, what);
    for (const auto &entry : node)
    {
        const std::string key = yamlKey(source, entry.first);
        const auto it = handlers.find(key);
        if (it != handlers.end())
        {
            if (mayBeEmpty.count(key) == 0)
                yamlRequireValue(source, what.empty() ? key : what + "." + key, entry.first, entry.second);
            it->second(entry.second);
            continue;
        }
        std::vector<std::string> known;
        for (const auto &h : handlers)
            known.push_back(h.first);
        throw CliError(yamlUnknownKey(source, what.empty() ? key : what + "." + key, entry.first, known));
    }
}

YAML::Node errt::cli::yamlLoadText(const std::string &text, const std::string &source)
{
    try
    {
        YAML::Node node = YAML::Load(text);
        rejectMoreThanOneDocument(text, source);
        return node;
    }
    catch (const YAML::Exception &e)
    {
        throw CliError(source + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
    }
}

YAML::Node errt::cli::yamlLoadFile(const std::string &path, const std::string &unreadableHint)
{
    return yamlLoadText(readTextFile(path, "a configuration", unreadableHint), path);
}
