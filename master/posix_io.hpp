#pragma once
// Writing all of a buffer to a file descriptor, the one loop the result file, the zip extraction
// and the watchdog's last message share (write() may write less than asked, or be interrupted).
#include <cerrno>
#include <cstddef>

#include <unistd.h>

namespace rotorsim::master {

// Returns false, with errno set, if a write fails for another reason than EINTR.
inline bool write_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}

}  // namespace rotorsim::master
