#pragma once
// Reading an input file whole, safely. Every Davit reader (meshes, offsets, study and vessel
// files) goes through readInputFile(), so that a path that is not a regular file (a folder, a
// FIFO, a socket, a character or block device such as /dev/zero or /dev/urandom) or a file
// larger than the limit for its kind is refused with a one-line FileError BEFORE anything is
// read: nothing blocks, nothing reads without end, nothing allocates more than the limit.
//
// How: stat() the path (following symbolic links) and refuse non-regular files and sizes over
// the limit; open it with O_NONBLOCK (opening a FIFO never waits for a writer), check the
// descriptor again with fstat() (the path may have been swapped in between), then read at most
// limit + 1 bytes (a file that grew past the limit is refused too).
//
// Limits (docs/cli.md, "Input limits"): JSON documents (studies, vessels) 16 MiB; mesh files
// 256 MiB (about 5 million binary STL triangles or 2 million text panels, far beyond what the
// panel method can solve); tables and offsets 64 MiB.

#include <cstdint>
#include <filesystem>
#include <string>

namespace davit {

inline constexpr std::uintmax_t kMiB = 1024 * 1024;
inline constexpr std::uintmax_t kJsonFileLimit = 16 * kMiB;
inline constexpr std::uintmax_t kMeshFileLimit = 256 * kMiB;
inline constexpr std::uintmax_t kTableFileLimit = 64 * kMiB;

/// The whole content of the regular file `path`. `what` names the kind of file in messages
/// ("mesh file", "study file"). Throws FileError (naming the path) when the path does not
/// exist, is a folder ("is a folder, not a mesh file"), is not a regular file, is larger than
/// `maxBytes`, or cannot be opened or read (permissions, I/O error).
std::string readInputFile(const std::filesystem::path& path, const std::string& what,
                          std::uintmax_t maxBytes);

/// The checks of readInputFile() without reading (for a reader that first looks at the name):
/// throws the same FileErrors for a missing path, a folder, a non-regular file, a file too large.
void checkInputFile(const std::filesystem::path& path, const std::string& what,
                    std::uintmax_t maxBytes);

} // namespace davit
