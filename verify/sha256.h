// sha256.h - SHA-256 (FIPS 180-4), for the digests of the files a bucket's
// verification read, published with its report. Written here: none of the
// verifier's libraries (SQLite, zstd) offers it, and it is 60 lines of the
// standard's own pseudo-code; tests/verify.cpp checks it against the
// standard's test vectors and against sha256sum.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace verify {

class Sha256 {
public:
    /// Hash `size` more bytes. Cost O(size).
    void update(const void* data, size_t size);
    /// The digest of everything given, as 64 lower-case hex digits. The
    /// object is then spent (update after hex is a logic error).
    std::string hex();

private:
    uint32_t h_[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    unsigned char block_[64] = {};
    size_t used_ = 0;     // bytes in block_
    uint64_t length_ = 0;  // bytes hashed
    void compress(const unsigned char* b);
};

}  // namespace verify
