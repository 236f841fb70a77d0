#pragma once
// A byte archive that saves or restores a model's internal state with one function for both
// directions (ar.io(member) writes when saving, reads when restoring), so save and restore can
// never disagree on layout. Used by FMU state get/set and (de)serialisation.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rotorsim::model {

class StateArchive {
public:
    // Saving archive.
    StateArchive() = default;
    // Restoring archive over bytes produced by a saving archive.
    StateArchive(const char* data, std::size_t size) : restoring_(true), read_(data), size_(size) {}

    bool restoring() const { return restoring_; }
    const std::vector<char>& bytes() const { return bytes_; }
    std::size_t remaining() const { return size_ - pos_; }

    template <class T>
        requires std::is_trivially_copyable_v<T>
    void io(T& value) {
        raw(&value, sizeof(T));
    }
    template <class T>
        requires std::is_trivially_copyable_v<T>
    void io(std::vector<T>& values) {
        std::uint64_t n = values.size();
        io(n);
        if (restoring_) {
            if (n * sizeof(T) > remaining()) throw std::runtime_error("FMU state is truncated");
            values.resize(n);
        }
        if (n) raw(values.data(), n * sizeof(T));
    }
    void io(std::string& s) {
        std::uint64_t n = s.size();
        io(n);
        if (restoring_) {
            if (n > remaining()) throw std::runtime_error("FMU state is truncated");
            s.assign(read_ + pos_, n);
            pos_ += n;
        } else {
            bytes_.insert(bytes_.end(), s.begin(), s.end());
        }
    }
    void io(std::vector<std::string>& v) {
        std::uint64_t n = v.size();
        io(n);
        if (restoring_) v.resize(n);
        for (auto& s : v) io(s);
    }

private:
    void raw(void* p, std::size_t n) {
        if (restoring_) {
            if (n > remaining()) throw std::runtime_error("FMU state is truncated");
            std::memcpy(p, read_ + pos_, n);
            pos_ += n;
        } else {
            const char* c = static_cast<const char*>(p);
            bytes_.insert(bytes_.end(), c, c + n);
        }
    }

    bool restoring_ = false;
    std::vector<char> bytes_;
    const char* read_ = nullptr;
    std::size_t size_ = 0;
    std::size_t pos_ = 0;
};

}  // namespace rotorsim::model
