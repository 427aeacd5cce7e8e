#pragma once
// Shared helpers of the libFuzzer targets (tests/fuzz).

#include <ompl/util/Console.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace errt::fuzz
{
    /** @brief Silence OMPL's console: the targets only look for crashes, leaks, UB and foreign exceptions. */
    inline void quietOmpl()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    }

    /** @brief A file in the temporary directory, unique to this process, removed on destruction. */
    class TempFile
    {
    public:
        explicit TempFile(const std::string &extension)
        {
            const char *dir = std::getenv("TMPDIR");
            path_ = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/errt_fuzz_" +
                    std::to_string(::getpid()) + extension;
        }
        ~TempFile() { std::remove(path_.c_str()); }
        TempFile(const TempFile &) = delete;
        TempFile &operator=(const TempFile &) = delete;

        /** @brief Replace the file's contents with @p size bytes at @p data; false when it cannot be written. */
        bool write(const std::uint8_t *data, std::size_t size) const
        {
            std::FILE *f = std::fopen(path_.c_str(), "wb");
            if (f == nullptr)
                return false;
            const bool ok = (size == 0 || std::fwrite(data, 1, size, f) == size);
            return std::fclose(f) == 0 && ok;
        }
        /** @brief The file's path. */
        const std::string &path() const { return path_; }

    private:
        std::string path_;
    };
}  // namespace errt::fuzz
