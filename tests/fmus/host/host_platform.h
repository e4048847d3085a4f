/* What differs between the platforms the test hosts (fmi_host.c, loop_host.c) are built for, in one place,
 * as the Modelica Reference FMUs keep it in FMI.h: the FMU's binaries folder for the platform compiled for,
 * loading a shared library and finding its symbols, listing the libraries the process has loaded, paths
 * and the resource location. The hosts themselves never test for a platform.
 *
 *   platform              FMI 2.0 folder  FMI 3.0 folder    library
 *   x86_64 Linux          linux64         x86_64-linux      .so
 *   aarch64 Linux         (none)          aarch64-linux     .so     FMI 2.0 has no aarch64 Linux folder: FMI 3.0 only
 *   x86_64 Windows        win64           x86_64-windows    .dll
 *   aarch64 macOS         darwin64        aarch64-darwin    .dylib  (this project's darwin64 binaries are arm64)
 *
 * Built with cc on Linux, or with zig cc -target x86_64-windows-gnu (link -lpsapi) or aarch64-linux-gnu.2.28
 * (see toolchain.py beside this file).
 */
#ifndef HOST_PLATFORM_H
#define HOST_PLATFORM_H

#include <stdio.h>
#include <string.h>

#if defined(_WIN32) && (defined(__x86_64__) || defined(_M_X64)) /* _M_X64: MSVC */
#define HOST_FMI2_PLATFORM "win64"
#define HOST_FMI3_PLATFORM "x86_64-windows"
#define HOST_LIBRARY_SUFFIX ".dll"
#elif defined(__APPLE__) && defined(__aarch64__)
#define HOST_FMI2_PLATFORM "darwin64"
#define HOST_FMI3_PLATFORM "aarch64-darwin"
#define HOST_LIBRARY_SUFFIX ".dylib"
#elif defined(__linux__) && defined(__x86_64__)
#define HOST_FMI2_PLATFORM "linux64"
#define HOST_FMI3_PLATFORM "x86_64-linux"
#define HOST_LIBRARY_SUFFIX ".so"
#elif defined(__linux__) && defined(__aarch64__)
#define HOST_FMI2_PLATFORM NULL /* FMI 2.0 names no folder for aarch64 Linux: only FMI 3.0 FMUs run here */
#define HOST_FMI3_PLATFORM "aarch64-linux"
#define HOST_LIBRARY_SUFFIX ".so"
#else
#error "the test hosts are built for x86_64 or aarch64 Linux, x86_64 Windows or aarch64 macOS only"
#endif

#ifdef _WIN32

#define WIN32_LEAN_AND_MEAN
#include <fcntl.h>
#include <io.h>
#include <windows.h>
#include <psapi.h>

#define HOST_SEPARATOR '\\'
#define HOST_LOAD_CALL "LoadLibraryExA"
#define host_strtok strtok_s

typedef HMODULE host_library;

/* Unix line ends on stdout and stderr, so that what the host prints reads the same on every platform. */
static inline void host_binary_stdio(void)
{
    _setmode(_fileno(stdout), _O_BINARY);
    _setmode(_fileno(stderr), _O_BINARY);
}

static char host_loading[4096]; /* the library host_load last tried, for host_error */

/* Why host_load failed, as dlerror says it: the library's path and the Windows error, without a line end. */
static inline const char *host_error(void)
{
    static char text[5120];
    DWORD code = GetLastError();
    int k = snprintf(text, sizeof text, "%s: ", host_loading);
    DWORD n = FormatMessageA(FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS, NULL, code, 0, text + k, (DWORD)(sizeof text - k), NULL);
    while (n && (text[k + n - 1] == '\n' || text[k + n - 1] == '\r' || text[k + n - 1] == ' ')) text[k + --n] = '\0';
    snprintf(text + k + n, sizeof text - k - n, " (error %lu)", (unsigned long)code);
    return text;
}

/* The library at path (made absolute), its dependencies searched first in its own folder (the FMU's
 * MuJoCo, mujoco.dll, sits beside the model's DLL), then where Windows looks by default; not on PATH. */
static inline host_library host_load(const char *path)
{
    DWORD n = GetFullPathNameA(path, sizeof host_loading, host_loading, NULL);
    if (n == 0 || n >= sizeof host_loading) return snprintf(host_loading, sizeof host_loading, "%s", path), NULL;
    return LoadLibraryExA(host_loading, NULL, LOAD_LIBRARY_SEARCH_DLL_LOAD_DIR | LOAD_LIBRARY_SEARCH_DEFAULT_DIRS);
}

static inline void *host_symbol(host_library lib, const char *name)
{
    FARPROC f = GetProcAddress(lib, name);
    void *p;
    memcpy(&p, &f, sizeof p); /* a function's address as the void * the hosts cast from, as dlsym's */
    return p;
}

static inline void host_unload(host_library lib) { FreeLibrary(lib); }

static inline int host_exists(const char *path) { return GetFileAttributesA(path) != INVALID_FILE_ATTRIBUTES; }

/* One "mapped PATH" line on stderr for every module (EXE and DLL) loaded in the process, by full path. */
static inline void host_print_mapped(void)
{
    HMODULE modules[1024];
    DWORD bytes = 0;
    if (!EnumProcessModules(GetCurrentProcess(), modules, sizeof modules, &bytes)) return;
    char name[4096];
    for (DWORD i = 0; i < bytes / sizeof(HMODULE) && i < 1024; i++)
        if (GetModuleFileNameA(modules[i], name, sizeof name)) fprintf(stderr, "mapped %s\n", name);
}

/* dir as an absolute path with backslashes, into out (of n bytes); 0 when it does not fit */
static inline int host_absolute(char *out, size_t n, const char *dir)
{
    DWORD k = GetFullPathNameA(dir, (DWORD)n, out, NULL);
    return k > 0 && k < n;
}

/* FMI 2.0's resource location of an unzipped FMU: file:///Z:/tmp/x/resources for Z:\tmp\x */
static inline void host_resource_uri(char *out, size_t n, const char *dir)
{
    char full[4096];
    if (!host_absolute(full, sizeof full, dir)) snprintf(full, sizeof full, "%s", dir);
    for (char *p = full; *p; p++)
        if (*p == '\\') *p = '/';
    snprintf(out, n, "file:///%s/resources", full);
}

/* FMI 3.0's resource path: native, with a trailing separator (Z:\tmp\x\resources\) */
static inline void host_resource_path(char *out, size_t n, const char *dir)
{
    char full[4096];
    if (!host_absolute(full, sizeof full, dir)) snprintf(full, sizeof full, "%s", dir);
    snprintf(out, n, "%s\\resources\\", full);
}

#else /* POSIX */

#include <dlfcn.h>
#include <unistd.h>

#define HOST_SEPARATOR '/'
#define HOST_LOAD_CALL "dlopen"
#define host_strtok strtok_r

typedef void *host_library;

static inline void host_binary_stdio(void) {}

static inline const char *host_error(void)
{
    const char *e = dlerror();
    return e ? e : "unknown error";
}

static inline host_library host_load(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }

static inline void *host_symbol(host_library lib, const char *name) { return dlsym(lib, name); }

static inline void host_unload(host_library lib) { dlclose(lib); }

static inline int host_exists(const char *path) { return access(path, F_OK) == 0; }

#ifdef __APPLE__
#include <mach-o/dyld.h>

/* One "mapped PATH" line on stderr for every image (executable, dylib) loaded in the process. */
static inline void host_print_mapped(void)
{
    for (uint32_t i = 0; i < _dyld_image_count(); i++) fprintf(stderr, "mapped %s\n", _dyld_get_image_name(i));
}
#else
/* One "mapped PATH" line on stderr for every shared library the process has mapped (each mapping of it). */
static inline void host_print_mapped(void)
{
    char line[65536];
    FILE *maps = fopen("/proc/self/maps", "r");
    while (maps && fgets(line, sizeof line, maps)) {
        char *so = strstr(line, "/");
        if (so && strstr(so, HOST_LIBRARY_SUFFIX)) fprintf(stderr, "mapped %s", so);
    }
    if (maps) fclose(maps);
}
#endif

/* FMI 2.0's resource location of an unzipped FMU: file:///tmp/x/resources for /tmp/x */
static inline void host_resource_uri(char *out, size_t n, const char *dir) { snprintf(out, n, "file://%s/resources", dir); }

/* FMI 3.0's resource path: native, with a trailing separator (/tmp/x/resources/) */
static inline void host_resource_path(char *out, size_t n, const char *dir) { snprintf(out, n, "%s/resources/", dir); }

#endif

/* The FMU's library for its FMI version on this platform, into path (of n bytes): FMI 3.0 when the unzipped FMU
 * in dir has binaries/HOST_FMI3_PLATFORM/ID.suffix, else FMI 2.0's binaries/HOST_FMI2_PLATFORM/ID.suffix.
 * Returns 3 or 2, or 0 (path then names the FMI 3.0 library looked for) where this platform has no FMI 2.0 folder. */
static inline int host_fmu_library(char *path, size_t n, const char *dir, const char *id)
{
    snprintf(path, n, "%s%cbinaries%c%s%c%s%s", dir, HOST_SEPARATOR, HOST_SEPARATOR, HOST_FMI3_PLATFORM, HOST_SEPARATOR, id, HOST_LIBRARY_SUFFIX);
    if (host_exists(path)) return 3;
    const char *fmi2 = HOST_FMI2_PLATFORM;
    if (!fmi2) return 0;
    snprintf(path, n, "%s%cbinaries%c%s%c%s%s", dir, HOST_SEPARATOR, HOST_SEPARATOR, fmi2, HOST_SEPARATOR, id, HOST_LIBRARY_SUFFIX);
    return 2;
}

#endif /* HOST_PLATFORM_H */
