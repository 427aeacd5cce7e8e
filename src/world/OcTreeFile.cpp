#include "OcTreeFile.h"

#include "OcTreeKeys.h"
#include "common/FileReplacement.h"

#include <errt/Exception.h>

#include <octomap/OcTree.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <locale>
#include <sstream>
#include <system_error>

namespace errt::detail
{
    namespace
    {
        const std::string kBinaryHeader = "# Octomap OcTree binary file";
        const std::string kFullHeader = "# Octomap OcTree file";
        const std::string kStartKey = "errt-start:";
        const std::string kDescriptionKey = "errt-description:";

        bool isSpace(char c)
        {
            return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
        }

        bool parseDouble(const std::string &s, double &out)
        {
            const char *b = s.data(), *e = s.data() + s.size();
            auto r = std::from_chars(b, e, out);
            return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
        }

        std::string printable(const std::string &s, std::size_t max = 40)
        {
            std::string out;
            for (char c : s.substr(0, max))
                out += (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
            if (s.size() > max)
                out += "...";
            return out;
        }

        // The %g form with the fewest significant digits (6 to 17) that reads back as the same double, whatever
        // the process's locale (printf's %g follows LC_NUMERIC).
        std::string formatDouble(double x)
        {
            std::array<char, 64> buffer{};
            char *end = buffer.data();
            for (int p = 6; p <= 17; ++p)
            {
                end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x, std::chars_format::general, p).ptr;
                double y = 0.0;
                const auto r = std::from_chars(buffer.data(), end, y);
                if (r.ec == std::errc() && y == x)
                    break;
            }
            return std::string(buffer.data(), end);
        }

        // Walks the node data of a file without building anything: counts nodes, checks the depth and the length.
        class DataValidator
        {
        public:
            DataValidator(const std::string &bytes, std::size_t offset, std::uint64_t announced,
                          const std::string &name)
                : data_(reinterpret_cast<const unsigned char *>(bytes.data())),
                  size_(bytes.size()),
                  pos_(offset),
                  announced_(announced),
                  name_(name)
            {
            }

            // .bt: each inner node is 2 bytes with 2 bits per child (00 absent, 10 free, 01 occupied, 11 inner).
            void walkBinary(int depth)
            {
                need(2);
                const unsigned codes = data_[pos_] | (static_cast<unsigned>(data_[pos_ + 1]) << 8);
                pos_ += 2;
                bool inner[8];
                for (int i = 0; i < 8; ++i)
                {
                    const unsigned code = (codes >> (2 * i)) & 3u;
                    inner[i] = code == 3u;
                    if (code != 0u)
                        addNode();
                    if (inner[i] && depth + 1 >= kTreeDepth)
                        tooDeep();
                }
                for (int i = 0; i < 8; ++i)
                    if (inner[i])
                        walkBinary(depth + 1);
            }

            // .ot (OcTree): each node is a float log-odds value and a byte of child flags, depth first.
            void walkFull(int depth)
            {
                need(sizeof(float) + 1);
                float value;
                std::memcpy(&value, data_ + pos_, sizeof(float));
                if (!std::isfinite(value))
                    throw Exception("'" + name_ + "' is corrupt: non-finite occupancy value at byte " +
                                    std::to_string(pos_));
                const unsigned mask = data_[pos_ + sizeof(float)];
                pos_ += sizeof(float) + 1;
                if (mask != 0u && depth >= kTreeDepth)
                    tooDeep();
                for (int i = 0; i < 8; ++i)
                    if (mask & (1u << i))
                    {
                        addNode();
                        walkFull(depth + 1);
                    }
            }

            std::uint64_t nodes() const { return nodes_; }
            std::size_t position() const { return pos_; }

        private:
            void need(std::size_t n)
            {
                if (size_ - pos_ < n)
                    throw Exception("'" + name_ + "' is truncated or corrupt: the tree data ends at byte " +
                                    std::to_string(size_) + " after " + std::to_string(nodes_) + " of the " +
                                    std::to_string(announced_) + " nodes its header announces");
            }
            void addNode()
            {
                if (++nodes_ > announced_)
                    throw Exception("'" + name_ + "' is corrupt: the tree data holds more nodes than the " +
                                    std::to_string(announced_) + " its header announces");
            }
            void tooDeep() const
            {
                throw Exception("'" + name_ + "' is corrupt: the tree is deeper than OctoMap's " +
                                std::to_string(kTreeDepth) + " levels (at byte " + std::to_string(pos_) + ")");
            }

            const unsigned char *data_;
            std::size_t size_;
            std::size_t pos_;
            std::uint64_t announced_;
            std::uint64_t nodes_{1};  // the root
            const std::string &name_;
        };
    }  // namespace

    OcTreeFileContents readOcTreeFile(const std::string &path)
    {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (status.type() == fs::file_type::not_found)
            throw Exception("cannot open '" + path + "': no such file");
        if (ec)
            throw Exception("cannot open '" + path + "': " + ec.message());
        if (!fs::is_regular_file(status))
            throw Exception("'" + path + "' is not a regular file");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Exception("cannot open '" + path + "': " + std::strerror(errno));
        std::string bytes;
        try
        {
            std::ostringstream ss;
            ss << in.rdbuf();
            bytes = ss.str();
        }
        catch (const std::bad_alloc &)
        {
            throw Exception("'" + path + "' is too large to read into memory");
        }
        if (in.bad())
            throw Exception("error while reading '" + path + "'");
        return parseOcTreeFile(bytes, path);
    }

    OcTreeFileContents parseOcTreeFile(const std::string &bytes, const std::string &name)
    {
        const std::string where = "'" + name + "'";
        if (bytes.empty())
            throw Exception(where + " is empty (0 bytes), not an OctoMap file");

        OcTreeFileContents out;
        std::size_t pos = bytes.find('\n');
        const std::string firstLine = bytes.substr(0, pos);
        if (firstLine.compare(0, kBinaryHeader.size(), kBinaryHeader) == 0)
            out.binary = true;
        else if (firstLine.compare(0, kFullHeader.size(), kFullHeader) == 0)
            out.binary = false;
        else
            throw Exception(where + " is not an OctoMap file: its first line must start with '" + kBinaryHeader +
                            "' (.bt) or '" + kFullHeader +
                            "' (.ot); pre-1.0 binary files must be converted with "
                            "OctoMap's convert_octree");
        pos = (pos == std::string::npos) ? bytes.size() : pos + 1;

        // Header: the same tokens OctoMap's AbstractOcTree::readHeader accepts, up to the line "data".
        const std::size_t n = bytes.size();
        auto skipSpace = [&] {
            while (pos < n && isSpace(bytes[pos]))
                ++pos;
        };
        auto token = [&] {
            skipSpace();
            const std::size_t b = pos;
            while (pos < n && !isSpace(bytes[pos]))
                ++pos;
            return bytes.substr(b, pos - b);
        };
        auto restOfLine = [&] {
            const std::size_t b = pos;
            while (pos < n && bytes[pos] != '\n')
                ++pos;
            std::string line = bytes.substr(b, pos - b);
            if (pos < n)
                ++pos;
            return line;
        };
        std::optional<std::string> id, res, size;
        bool haveData = false;
        while (!haveData)
        {
            const std::string t = token();
            if (t.empty())
                throw Exception(where + " is truncated or corrupt: its header has no 'data' line");
            if (t == "data")
            {
                restOfLine();
                haveData = true;
            }
            else if (t[0] == '#')
            {
                std::string comment = t.substr(1) + restOfLine();
                const std::size_t k = comment.find_first_not_of(" \t");
                comment = (k == std::string::npos) ? std::string() : comment.substr(k);
                if (!comment.empty() && comment.back() == '\r')
                    comment.pop_back();
                if (comment.compare(0, kStartKey.size(), kStartKey) == 0)
                {
                    std::istringstream ss(comment.substr(kStartKey.size()));
                    std::string a, b, c, extra;
                    Eigen::Vector3d p;
                    if (!(ss >> a >> b >> c) || (ss >> extra) || !parseDouble(a, p.x()) || !parseDouble(b, p.y()) ||
                        !parseDouble(c, p.z()))
                        throw Exception(where + " has a malformed '# " + kStartKey +
                                        "' line (expected three finite "
                                        "numbers): '" +
                                        printable(comment) + "'");
                    out.start = p;
                }
                else if (comment.compare(0, kDescriptionKey.size(), kDescriptionKey) == 0)
                {
                    std::string d = comment.substr(kDescriptionKey.size());
                    const std::size_t f = d.find_first_not_of(" \t");
                    out.description = (f == std::string::npos) ? std::string() : d.substr(f);
                }
            }
            else if (t == "id")
                id = token();
            else if (t == "res")
                res = token();
            else if (t == "size")
                size = token();
            else
                restOfLine();  // OctoMap skips unknown keywords too
        }
        const std::size_t dataOffset = pos;

        if (!id || id->empty())
            throw Exception(where + " is corrupt: its header has no 'id'");
        out.treeType = (*id == "1") ? "OcTree" : *id;  // OctoMap's deprecated id
        if (!out.binary && out.treeType != "OcTree")
            throw Exception(where + " holds an octree of type '" + printable(out.treeType) +
                            "'; only 'OcTree' files can be loaded as a world");
        double resolution = 0.0;
        if (!res || !parseDouble(*res, resolution) || !(resolution > 0.0))
            throw Exception(where + " is corrupt: its header's 'res' is '" + printable(res.value_or("")) +
                            "' (must be a positive finite number)");
        std::uint64_t announced = 0;
        {
            const std::string s = size.value_or("");
            auto r = std::from_chars(s.data(), s.data() + s.size(), announced);
            if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() ||
                announced > std::numeric_limits<unsigned>::max())
                throw Exception(where + " is corrupt: its header's 'size' is '" + printable(s) +
                                "' (must be a node count)");
        }
        if (announced == 0)
            throw Exception(where + " holds an empty tree (no voxels)");

        DataValidator validator(bytes, dataOffset, announced, name);
        if (out.binary)
            validator.walkBinary(0);
        else
            validator.walkFull(0);
        if (validator.nodes() != announced)
            throw Exception(where + " is corrupt: its header announces " + std::to_string(announced) +
                            " nodes but the tree data holds " + std::to_string(validator.nodes()));
        if (validator.nodes() == 1)
            throw Exception(where + " holds an empty tree (no voxels)");
        const std::size_t end = validator.position();
        if (end != n)
            OMPL_WARN("OctoMap file '%s': ignoring %zu bytes after the tree data", name.c_str(), n - end);

        // The data is well formed: let OctoMap build the tree from it.
        out.tree = std::make_shared<octomap::OcTree>(resolution);
        MemoryBuffer buffer(bytes.data() + dataOffset, bytes.data() + end);
        std::istream stream(&buffer);
        if (out.binary)
            out.tree->readBinaryData(stream);
        else
            out.tree->readData(stream);
        if (!stream || buffer.consumed() != end - dataOffset || out.tree->size() != announced)
            throw Exception(where + ": OctoMap could not read the tree data");
        return out;
    }

    void writeOcTreeFile(const std::string &path, const octomap::OcTree &tree,
                         const std::optional<Eigen::Vector3d> &start, const std::string &description)
    {
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ext != ".bt" && ext != ".ot")
            throw Exception("cannot write the OctoMap file '" + path + "': the extension is '" + ext +
                            "'; use .bt (binary) or .ot (full)");
        const bool binary = ext == ".bt";

        std::ostringstream os(std::ios::out | std::ios::binary);
        os.imbue(std::locale::classic());  // "size 12345" also where the global locale groups digits
        os << (binary ? kBinaryHeader : kFullHeader) << "\n";
        os << "# (feel free to add / change comments, but leave the first line as it is!)\n";
        if (!description.empty())
        {
            std::string d = description;
            std::replace_if(
                d.begin(), d.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
            os << "# " << kDescriptionKey << " " << d << "\n";
        }
        if (start)
            os << "# " << kStartKey << " " << formatDouble(start->x()) << " " << formatDouble(start->y()) << " "
               << formatDouble(start->z()) << "\n";
        os << "id OcTree\n";
        os << "size " << tree.calcNumNodes() << "\n";
        os << "res " << formatDouble(tree.getResolution()) << "\n";
        os << "data\n";
        if (binary)
            tree.writeBinaryData(os);
        else
            tree.writeData(os);
        replaceFile(path, os.str(), "the OctoMap file");
    }
}  // namespace errt::detail
