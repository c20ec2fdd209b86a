// sfc: the toolbox's front door. `sfc NAME ARGS...` runs the tool `sfc-NAME` installed beside it
// (scan, scene, mesh, register, integrate, clean, segment, fit, listen, ...), the way git runs its
// subcommands, so each tool stays a small program over its library.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path own_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : exe.parent_path();
}

std::set<std::string> tools(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string n = it->path().filename().string();
    if (n.rfind("sfc-", 0) == 0 && n != "sfc-brick" && ::access(it->path().c_str(), X_OK) == 0) names.insert(n.substr(4));
  }
  return names;
}

int usage(const fs::path& dir, FILE* out) {
  std::fprintf(out, "usage: sfc TOOL [ARGS...]   (sfc TOOL --help for a tool's own options)\n\ntools:\n");
  for (const auto& t : tools(dir)) std::fprintf(out, "  %s\n", t.c_str());
  std::fprintf(out, "\nThe brick host itself is sfc-brick.\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = own_dir();
  if (argc < 2) return usage(dir, stderr);
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") return usage(dir, stdout);
  if (name == "--version") {
    std::printf("sfc " SFC_VERSION "\n");
    return 0;
  }
  fs::path tool = dir / ("sfc-" + name);
  argv[1] = const_cast<char*>(tool.c_str());
  ::execv(tool.c_str(), argv + 1);
  if (errno == ENOENT) {
    std::fprintf(stderr, "sfc: no tool '%s' (no %s). ", name.c_str(), tool.c_str());
    usage(dir, stderr);
    return 2;
  }
  std::fprintf(stderr, "sfc: cannot run %s: %s\n", tool.c_str(), std::strerror(errno));
  return 126;
}
