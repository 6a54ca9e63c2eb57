// LD_PRELOAD shim for storage fault tests: while the file named by
// $CSPACE_FAULT_TRIGGER exists, every write, pwrite, fsync and fdatasync on a
// descriptor whose path contains "scenes.sqlite3" fails with EIO, as a dying
// disk would. Everything else passes through to libc.
#include <dlfcn.h>
#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

bool Faulty(int fd) {
  const char* trigger = std::getenv("CSPACE_FAULT_TRIGGER");
  struct stat st;
  if (trigger == nullptr || stat(trigger, &st) != 0) return false;
  char link[64], path[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return false;
  path[n] = '\0';
  return std::strstr(path, "scenes.sqlite3") != nullptr;
}

template <class F>
F Next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t n) {
  static auto real = Next<ssize_t (*)(int, const void*, size_t)>("write");
  if (Faulty(fd)) return errno = EIO, -1;
  return real(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  static auto real = Next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (Faulty(fd)) return errno = EIO, -1;
  return real(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off64_t off) {
  static auto real = Next<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  if (Faulty(fd)) return errno = EIO, -1;
  return real(fd, buf, n, off);
}

int fsync(int fd) {
  static auto real = Next<int (*)(int)>("fsync");
  if (Faulty(fd)) return errno = EIO, -1;
  return real(fd);
}

int fdatasync(int fd) {
  static auto real = Next<int (*)(int)>("fdatasync");
  if (Faulty(fd)) return errno = EIO, -1;
  return real(fd);
}

}  // extern "C"
