#pragma once
// The wire format between rotorsim-master and its fmu-worker processes (--isolate): one request
// per FMI call, one reply per request, over a stream socket. Both ends are the same executable,
// so values travel in host byte order and layout; lengths are still checked on every read so a
// truncated or garbled frame is an error, never an overrun.
//
//   frame   = u32 length of the payload, payload
//   request = u8 Op, the call's arguments (below)
//   reply   = i32 status (an fmi2Status; for Load/Instantiate 0 = success), then the outputs,
//             present only when the status is fmi2OK or fmi2Warning
//
// Arrays are u64 count + elements; strings are u64 length + bytes.
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <sys/socket.h>

namespace rotorsim::master::worker_protocol {

enum class Op : std::uint8_t {
    Load = 1,                 // so_path, display, entry -> status 0, or 1 + message (an InputError)
    Instantiate,              // name, guid, resource_uri, u8 logging_on -> 0 (ok) or 1 (NULL)
    SetDebugLogging,          // u8 on (all categories)
    SetupExperiment,          // u8 tol_defined, f64 tol, f64 start, u8 stop_defined, f64 stop
    EnterInitializationMode,  //
    ExitInitializationMode,   //
    DoStep,                   // f64 t, f64 h, u8 noSetFMUStatePriorToCurrentPoint
    Terminate,                //
    FreeInstance,             // -> 0; the worker exits when the socket closes afterwards
    GetBooleanStatus,         // i32 kind -> i32 value
    GetRealStatus,            // i32 kind -> f64 value
    GetReal,                  // u32[] vr -> f64[]
    GetInteger,               // u32[] vr -> i32[]
    GetBoolean,               // u32[] vr -> i32[]
    GetString,                // u32[] vr -> string[]
    SetReal,                  // u32[] vr, f64[]
    SetInteger,               // u32[] vr, i32[]
    SetBoolean,               // u32[] vr, i32[]
    SetString,                // u32[] vr, string[]
    // FMU states stay in the worker; the master holds the worker's pointer as an opaque u64.
    GetFMUstate,              // u64 state (0 = new copy) -> u64 state
    SetFMUstate,              // u64 state
    FreeFMUstate,             // u64 state
};

// Larger frames are refused as garbled (a real request stays far below).
constexpr std::uint32_t kMaxFrame = 1u << 30;

class ProtocolError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Builds one frame in a reusable buffer.
class Writer {
public:
    void begin() { buf_.assign(4, 0); }
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        append(&v, sizeof v);
    }
    template <class T>
    void put_array(const T* p, std::size_t n) {
        static_assert(std::is_trivially_copyable_v<T>);
        put<std::uint64_t>(n);
        if (n) append(p, n * sizeof(T));
    }
    void put_string(const std::string& s) {
        put<std::uint64_t>(s.size());
        append(s.data(), s.size());
    }
    void put_strings(const std::string* s, std::size_t n) {
        put<std::uint64_t>(n);
        for (std::size_t i = 0; i < n; ++i) put_string(s[i]);
    }
    // Writes the length prefix; the frame is data()[0 .. size()).
    void finish() {
        auto len = static_cast<std::uint32_t>(buf_.size() - 4);
        std::memcpy(buf_.data(), &len, 4);
    }
    const char* data() const { return buf_.data(); }
    std::size_t size() const { return buf_.size(); }

private:
    void append(const void* p, std::size_t n) {
        const char* c = static_cast<const char*>(p);
        buf_.insert(buf_.end(), c, c + n);
    }
    std::vector<char> buf_;
};

// Reads the payload of one frame; every read is bounds-checked.
class Reader {
public:
    Reader(const char* p, std::size_t n) : p_(p), end_(p + n) {}
    template <class T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        std::memcpy(&v, take(sizeof v), sizeof v);
        return v;
    }
    // The element count of an array, checked against the bytes left (each element >= min_size).
    std::size_t count(std::size_t min_size) {
        auto n = get<std::uint64_t>();
        if (min_size && n > static_cast<std::uint64_t>(end_ - p_) / min_size) throw ProtocolError("array too long");
        return static_cast<std::size_t>(n);
    }
    template <class T>
    void get_array(std::vector<T>& out) {
        std::size_t n = count(sizeof(T));
        out.resize(n);
        if (n) std::memcpy(out.data(), take(n * sizeof(T)), n * sizeof(T));
    }
    // Exactly n elements into out[0..n) (the caller knows n from its request).
    template <class T>
    void get_array(T* out, std::size_t n) {
        if (count(sizeof(T)) != n) throw ProtocolError("array of the wrong length");
        if (n) std::memcpy(out, take(n * sizeof(T)), n * sizeof(T));
    }
    std::string get_string() {
        std::size_t n = count(1);
        return std::string(take(n), n);
    }
    void get_string(std::string& out) {
        std::size_t n = count(1);
        out.assign(take(n), n);
    }
    bool at_end() const { return p_ == end_; }

private:
    const char* take(std::size_t n) {
        if (static_cast<std::size_t>(end_ - p_) < n) throw ProtocolError("truncated message");
        const char* r = p_;
        p_ += n;
        return r;
    }
    const char* p_;
    const char* end_;
};

// Blocking I/O for the worker's side (the master's side adds deadlines). MSG_NOSIGNAL: a
// vanished peer is an error return, not SIGPIPE.
inline bool send_all(int fd, const char* p, std::size_t n) {
    while (n) {
        ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}
inline bool recv_all(int fd, char* p, std::size_t n) {
    while (n) {
        ssize_t r = ::recv(fd, p, n, 0);
        if (r == 0) return false;
        if (r < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += r;
        n -= static_cast<std::size_t>(r);
    }
    return true;
}
// One frame's payload into `buf`; false on EOF or error (the peer is gone).
inline bool recv_frame(int fd, std::vector<char>& buf) {
    std::uint32_t len = 0;
    if (!recv_all(fd, reinterpret_cast<char*>(&len), 4)) return false;
    if (len > kMaxFrame) return false;
    buf.resize(len);
    return recv_all(fd, buf.data(), len);
}

}  // namespace rotorsim::master::worker_protocol
