#include "scene/gltf_files.h"

#include "scene/gltf_limits.h"

#include <cerrno>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace glint::scene::gltf {
namespace fs = std::filesystem;
namespace {

std::string statProblem(int error) {
    switch (error) {
    case ENOENT:
    case ENOTDIR:
        return "no such file";
    case EACCES:
        return "permission denied";
    default:
        return "cannot be opened";
    }
}

std::string typeProblem(const struct stat& st) {
    if (S_ISDIR(st.st_mode))
        return "is a directory";
    if (!S_ISREG(st.st_mode))
        return "not a regular file";
    if (static_cast<std::uint64_t>(st.st_size) > kMaxFileBytes)
        return "is larger than the " + std::to_string(kMaxFileBytes >> 20) + " MiB limit";
    return {};
}

bool inside(const fs::path& folder, const fs::path& p) {
    const fs::path rel = p.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != ".." && rel.is_relative();
}

int hexValue(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

// tinygltf hands callbacks `folder + "/" + decodedUri`; anything else (its "." fallback) is refused.
bool relativePart(const std::string& folder, const std::string& joined, std::string& rel) {
    const std::string prefix = !folder.empty() && folder.back() == '/' ? folder : folder + "/";
    if (joined.compare(0, prefix.size(), prefix) != 0)
        return false;
    rel = joined.substr(prefix.size());
    return true;
}

bool fileExists(const std::string& path, void* user) {
    const auto& folder = *static_cast<const std::string*>(user);
    std::string rel, problem;
    return relativePart(folder, path, rel) && !resolveInFolder(folder, rel, problem).empty();
}

std::string expandFilePath(const std::string& path, void*) {
    return path; // tinygltf's default runs wordexp (~ and $VAR expansion): never for file contents
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto& folder = *static_cast<const std::string*>(user);
    std::string rel, problem;
    if (!relativePart(folder, path, rel)) {
        *err = "points outside the scene's folder";
        return false;
    }
    const std::string resolved = resolveInFolder(folder, rel, problem);
    if (resolved.empty() || !readRegularFile(resolved, *out, problem)) {
        *err = problem;
        return false;
    }
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "glint never writes files while loading a scene";
    return false;
}

} // namespace

bool readRegularFile(const std::string& path, std::vector<uint8_t>& out, std::string& problem) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        problem = statProblem(errno);
        return false;
    }
    if (problem = typeProblem(st); !problem.empty())
        return false;
    // O_NONBLOCK: should the file be swapped for a FIFO after the stat, open must not wait for a writer.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        problem = statProblem(errno);
        return false;
    }
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !(problem = typeProblem(opened)).empty()) {
        if (problem.empty())
            problem = "cannot be opened";
        ::close(fd);
        return false;
    }
    out.resize(static_cast<std::size_t>(opened.st_size));
    std::size_t done = 0;
    while (done < out.size()) {
        const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        done += static_cast<std::size_t>(n);
    }
    ::close(fd);
    out.resize(done); // a file that shrank while being read is simply shorter
    return true;
}

std::string canonicalFolder(const std::string& folder) {
    std::error_code ec;
    const fs::path abs = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), ec);
    if (ec)
        return {};
    const fs::path canon = fs::weakly_canonical(abs, ec);
    return ec ? std::string() : canon.lexically_normal().string();
}

bool percentDecode(const std::string& uri, std::string& decoded) {
    decoded.clear();
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            decoded += ' ';
        } else if (uri[i] == '%') {
            if (i + 2 >= uri.size() || hexValue(uri[i + 1]) < 0 || hexValue(uri[i + 2]) < 0)
                return false;
            decoded += static_cast<char>(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2]));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    return decoded.find('\0') == std::string::npos;
}

std::string resolveInFolder(const std::string& folder, const std::string& decoded, std::string& problem) {
    if (decoded.empty()) {
        problem = "is empty";
        return {};
    }
    if (decoded.front() == '/' || decoded.front() == '\\' || fs::path(decoded).is_absolute()) {
        problem = "is an absolute path; only paths relative to the scene's folder are allowed";
        return {};
    }
    const fs::path base(folder);
    const fs::path lexical = (base / decoded).lexically_normal();
    // Checked before touching the file system, so nothing outside the folder is ever looked at.
    if (!inside(base, lexical)) {
        problem = "points outside the scene's folder";
        return {};
    }
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(lexical, ec);
    if (ec) {
        problem = "cannot be resolved";
        return {};
    }
    if (!inside(base, canon)) {
        problem = "points outside the scene's folder (through a symbolic link)";
        return {};
    }
    struct stat st {};
    if (::stat(canon.c_str(), &st) != 0) {
        problem = statProblem(errno);
        return {};
    }
    if (problem = typeProblem(st); !problem.empty())
        return {};
    return canon.string();
}

tinygltf::FsCallbacks confinedCallbacks(const std::string& folder) {
    return {fileExists, expandFilePath, readWholeFile, writeWholeFile,
            const_cast<void*>(static_cast<const void*>(&folder))};
}

} // namespace glint::scene::gltf
