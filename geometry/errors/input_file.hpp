#pragma once
/// Reading untrusted input files, the one way every loader does it (scene, hand, robot and
/// simulation files, URDFs, meshes): only regular files, each with a size limit, so that a FIFO,
/// a device or an endless stream is refused at once instead of hanging or filling memory.

#include <cstddef>
#include <string>

namespace pushgrasp {

/// The contents of the regular file at `path`. Throws InputError (one diagnostic naming `path`,
/// no line) when the path does not exist, is not a regular file ("cannot read the <what>: it is
/// a FIFO"; symbolic links are followed to their target), cannot be opened or read, or holds
/// more than `max_bytes` ("the <what> is larger than N MiB", N = max_bytes / 2^20, rounded up).
/// `what` names the kind of file in messages, e.g. "scene file". Never blocks on the open: the
/// file is opened non-blocking and checked with fstat before a byte is read.
std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

/// Throws InputError as ReadInputFile does, without reading: for files a library opens itself.
/// The check and the library's later open are not atomic; that race is the caller's to accept.
void CheckInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

}  // namespace pushgrasp
