#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace errt::cli
{
    /** @brief "SOURCE:LINE: key 'KEY'", the prefix of every configuration error. */
    std::string yamlWhere(const std::string &source, const std::string &key, const YAML::Node &node);
    /** @brief The text of map key @p key; CliError when it is not plain text (a list or map used as a key). */
    std::string yamlKey(const std::string &source, const YAML::Node &key);
    /** @brief "SOURCE:LINE: key 'KEY' is unknown (did you mean 'K'?); known keys: ..." for an unknown @p key. */
    std::string yamlUnknownKey(const std::string &source, const std::string &key, const YAML::Node &node,
                               const std::vector<std::string> &known);
    /** @brief A text (a scalar), else CliError naming @p key. */
    std::string yamlText(const std::string &source, const std::string &key, const YAML::Node &node);
    /** @brief A finite number, else CliError naming @p key. */
    double yamlNumber(const std::string &source, const std::string &key, const YAML::Node &node);
    /** @brief An integer in [@p min, @p max], else CliError naming @p key (the parameter's own range may be checked
     *  later, where it is used). */
    unsigned long long yamlInteger(const std::string &source, const std::string &key, const YAML::Node &node,
                                   unsigned long long max, unsigned long long min = 0);
    /** @brief true or false, else CliError naming @p key. */
    bool yamlBoolean(const std::string &source, const std::string &key, const YAML::Node &node);
    /** @brief A list of 3 numbers, or one number for all three, else CliError naming @p key. */
    Eigen::Vector3d yamlVector3(const std::string &source, const std::string &key, const YAML::Node &node);
    /** @brief A list of exactly @p size numbers, else CliError naming @p key. */
    Eigen::VectorXd yamlVector(const std::string &source, const std::string &key, const YAML::Node &node,
                               std::size_t size);
    /** @brief The radians of an angle key given in @p degrees (theta_s, max_in_flight_turn): degrees * pi / 180. */
    double yamlRadians(double degrees);
    /**
     * @brief The degrees to write for the angle @p radians: of the numbers within 8 ulps of radians * 180 / pi and
     * its roundings to 1-17 digits, the shortest that yamlRadians() maps back to exactly @p radians (always found
     * for an angle a file gave, yamlRadians() of its degrees); else the product, which maps back within an ulp.
     */
    double yamlDegrees(double radians);
    /** @brief @p v in the shortest decimal form that reads back as exactly @p v (e.g. 0.1, 1e-07, 1500). */
    std::string yamlNumberText(double v);
    /** @brief One of the strings @p allowed, else CliError naming @p key and listing them. */
    std::string yamlChoice(const std::string &source, const std::string &key, const YAML::Node &node,
                           const std::vector<std::string> &allowed);

    /**
     * @brief A CliError "SOURCE:LINE: key 'WHAT.KEY' is given twice (first at line L)" when the map @p node holds a
     * key more than once (YAML forbids it; yaml-cpp keeps both, and a later one would silently win).
     */
    void yamlRejectDuplicateKeys(const YAML::Node &node, const std::string &source, const std::string &what);

    /**
     * @brief CliError "SOURCE:LINE: key 'KEY': has no value" when @p value is null (`key:` with nothing after it, or
     * `~`), at the line of @p keyNode: an empty value's own mark is the line of whatever follows it.
     */
    void yamlRequireValue(const std::string &source, const std::string &key, const YAML::Node &keyNode,
                          const YAML::Node &value);

    /** @brief One handler per allowed key. */
    using YamlHandlers = std::map<std::string, std::function<void(const YAML::Node &)>>;
    /**
     * @brief Strict map parsing: calls the handler of every key of the map @p node; an unknown key is a CliError
     * naming it and @p source and suggesting the closest known key. @p what names the map in messages and prefixes
     * its keys ("what.key"); empty for the top level of a file. A null @p node (an empty map) calls no handler. A key
     * given twice is an error (yamlRejectDuplicateKeys()), and so is a key without a value (yamlRequireValue()),
     * unless it is one of @p mayBeEmpty (a section whose handler takes an empty one as all defaults, or a key that is
     * documentation only).
     */
    void yamlParseMap(const YAML::Node &node, const std::string &source, const std::string &what,
                      const YamlHandlers &handlers, const std::set<std::string> &mayBeEmpty = {});
    /**
     * @brief Parse the YAML text @p text, named @p source in messages; CliError naming the line of invalid YAML, and
     * when the text holds more than one document (yaml-cpp would read the first alone).
     */
    YAML::Node yamlLoadText(const std::string &text, const std::string &source);
    /**
     * @brief Read and parse the YAML file @p path; CliError naming the file (and the line for invalid YAML) on
     * failure (as readTextFile()), and for a file holding more than one YAML document.
     * @p unreadableHint is appended to the message for a file that cannot be opened.
     */
    YAML::Node yamlLoadFile(const std::string &path, const std::string &unreadableHint = "");
}  // namespace errt::cli
