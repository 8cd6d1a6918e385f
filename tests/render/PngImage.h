#pragma once

// A minimal PNG decoder for the browser test's screenshots: 8-bit greyscale, grey-alpha, RGB or RGBA,
// not interlaced, with its own inflate (RFC 1950/1951: stored, fixed and dynamic Huffman blocks), so
// the test needs no image library. CRCs and the Adler-32 checksum are not verified.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmgp::test {

/// A decoded image, 4 bytes (R, G, B, A) per pixel, rows top to bottom.
struct RgbaImage {
    std::uint32_t width{0};
    std::uint32_t height{0};
    std::vector<std::uint8_t> rgba;
};

namespace internal {

class Inflater {
public:
    explicit Inflater(const std::vector<std::uint8_t>& input) : in_(input) {}

    std::vector<std::uint8_t> zlib() {
        if (in_.size() < 2) throw std::runtime_error("PNG: zlib stream too short");
        const unsigned cmf = in_[0], flg = in_[1];
        if ((cmf & 0x0F) != 8 || (cmf * 256 + flg) % 31 != 0 || (flg & 0x20) != 0) {
            throw std::runtime_error("PNG: bad zlib header");
        }
        pos_ = 2;
        int last = 0;
        while (!last) {
            last = bits(1);
            const int type = bits(2);
            if (type == 0) {
                stored();
            } else if (type == 1) {
                fixed();
            } else if (type == 2) {
                dynamic();
            } else {
                throw std::runtime_error("PNG: bad deflate block type");
            }
        }
        return out_;
    }

private:
    struct Huffman {
        std::array<int, 16> count{};
        std::vector<int> symbol;
    };

    int bits(int need) {
        std::uint32_t value = bitBuffer_;
        while (bitCount_ < need) {
            if (pos_ >= in_.size()) throw std::runtime_error("PNG: deflate stream ends early");
            value |= static_cast<std::uint32_t>(in_[pos_++]) << bitCount_;
            bitCount_ += 8;
        }
        bitBuffer_ = value >> need;
        bitCount_ -= need;
        return static_cast<int>(value & ((1u << need) - 1u));
    }

    static Huffman build(const int* lengths, int n) {
        Huffman h;
        for (int i = 0; i < n; ++i) ++h.count[lengths[i]];
        h.count[0] = 0;
        std::array<int, 16> offset{};
        for (int len = 1; len < 15; ++len) offset[len + 1] = offset[len] + h.count[len];
        h.symbol.assign(n, 0);
        for (int i = 0; i < n; ++i) {
            if (lengths[i] != 0) h.symbol[offset[lengths[i]]++] = i;
        }
        return h;
    }

    int decode(const Huffman& h) {
        int code = 0, first = 0, index = 0;
        for (int len = 1; len <= 15; ++len) {
            code |= bits(1);
            const int count = h.count[len];
            if (code - count < first) return h.symbol[index + (code - first)];
            index += count;
            first += count;
            first <<= 1;
            code <<= 1;
        }
        throw std::runtime_error("PNG: bad Huffman code");
    }

    void stored() {
        bitBuffer_ = 0;
        bitCount_ = 0;
        if (pos_ + 4 > in_.size()) throw std::runtime_error("PNG: stored block ends early");
        const unsigned len = in_[pos_] | (in_[pos_ + 1] << 8);
        const unsigned nlen = in_[pos_ + 2] | (in_[pos_ + 3] << 8);
        if (len != (~nlen & 0xFFFFu)) throw std::runtime_error("PNG: bad stored block length");
        pos_ += 4;
        if (pos_ + len > in_.size()) throw std::runtime_error("PNG: stored block ends early");
        out_.insert(out_.end(), in_.begin() + static_cast<long>(pos_), in_.begin() + static_cast<long>(pos_ + len));
        pos_ += len;
    }

    void codes(const Huffman& lengthCode, const Huffman& distanceCode) {
        static const int kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                            31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
        static const int kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                             2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
        static const int kDistanceBase[30] = {1,    2,    3,    4,    5,    7,    9,    13,    17,    25,
                                              33,   49,   65,   97,   129,  193,  257,  385,   513,   769,
                                              1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
        static const int kDistanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                               6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
        for (;;) {
            int symbol = decode(lengthCode);
            if (symbol < 256) {
                out_.push_back(static_cast<std::uint8_t>(symbol));
            } else if (symbol == 256) {
                return;
            } else {
                symbol -= 257;
                if (symbol >= 29) throw std::runtime_error("PNG: bad length symbol");
                const int length = kLengthBase[symbol] + bits(kLengthExtra[symbol]);
                const int d = decode(distanceCode);
                if (d >= 30) throw std::runtime_error("PNG: bad distance symbol");
                const std::size_t distance = static_cast<std::size_t>(kDistanceBase[d] + bits(kDistanceExtra[d]));
                if (distance > out_.size()) throw std::runtime_error("PNG: distance too far back");
                for (int i = 0; i < length; ++i) out_.push_back(out_[out_.size() - distance]);
            }
        }
    }

    void fixed() {
        int lengths[288 + 30];
        for (int i = 0; i < 144; ++i) lengths[i] = 8;
        for (int i = 144; i < 256; ++i) lengths[i] = 9;
        for (int i = 256; i < 280; ++i) lengths[i] = 7;
        for (int i = 280; i < 288; ++i) lengths[i] = 8;
        for (int i = 0; i < 30; ++i) lengths[288 + i] = 5;
        codes(build(lengths, 288), build(lengths + 288, 30));
    }

    void dynamic() {
        static const int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
        const int nlen = bits(5) + 257, ndist = bits(5) + 1, ncode = bits(4) + 4;
        if (nlen > 286 || ndist > 30) throw std::runtime_error("PNG: bad dynamic block counts");
        int lengths[320] = {};
        for (int i = 0; i < ncode; ++i) lengths[kOrder[i]] = bits(3);
        const Huffman codeLengths = build(lengths, 19);
        int index = 0;
        while (index < nlen + ndist) {
            int symbol = decode(codeLengths);
            if (symbol < 16) {
                lengths[index++] = symbol;
                continue;
            }
            int value = 0, repeat = 0;
            if (symbol == 16) {
                if (index == 0) throw std::runtime_error("PNG: repeat with no previous length");
                value = lengths[index - 1];
                repeat = 3 + bits(2);
            } else if (symbol == 17) {
                repeat = 3 + bits(3);
            } else {
                repeat = 11 + bits(7);
            }
            if (index + repeat > nlen + ndist) throw std::runtime_error("PNG: too many lengths");
            while (repeat-- > 0) lengths[index++] = value;
        }
        codes(build(lengths, nlen), build(lengths + nlen, ndist));
    }

    const std::vector<std::uint8_t>& in_;
    std::size_t pos_{0};
    std::uint32_t bitBuffer_{0};
    int bitCount_{0};
    std::vector<std::uint8_t> out_;
};

inline std::uint32_t bigEndian(const std::string& s, std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 3]));
}

}  // namespace internal

/// Decodes a PNG file's bytes. @throws std::runtime_error for anything it does not support.
inline RgbaImage decodePng(const std::string& bytes) {
    static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
    if (bytes.compare(0, 8, kSignature) != 0) throw std::runtime_error("PNG: bad signature");
    RgbaImage image;
    int colorType = -1;
    std::vector<std::uint8_t> compressed;
    for (std::size_t at = 8; at + 12 <= bytes.size();) {
        const std::uint32_t length = internal::bigEndian(bytes, at);
        const std::string type = bytes.substr(at + 4, 4);
        if (at + 12 + length > bytes.size()) throw std::runtime_error("PNG: chunk ends early");
        const std::size_t data = at + 8;
        if (type == "IHDR") {
            image.width = internal::bigEndian(bytes, data);
            image.height = internal::bigEndian(bytes, data + 4);
            const int bitDepth = static_cast<std::uint8_t>(bytes[data + 8]);
            colorType = static_cast<std::uint8_t>(bytes[data + 9]);
            const int interlace = static_cast<std::uint8_t>(bytes[data + 12]);
            if (bitDepth != 8 || interlace != 0 ||
                (colorType != 0 && colorType != 2 && colorType != 4 && colorType != 6)) {
                throw std::runtime_error("PNG: only 8-bit, non-interlaced grey/RGB(A) images are supported");
            }
        } else if (type == "IDAT") {
            compressed.insert(compressed.end(), bytes.begin() + static_cast<long>(data),
                              bytes.begin() + static_cast<long>(data + length));
        } else if (type == "IEND") {
            break;
        }
        at += 12 + length;
    }
    if (colorType < 0) throw std::runtime_error("PNG: no IHDR chunk");
    const std::size_t channels = colorType == 0 ? 1 : colorType == 4 ? 2 : colorType == 2 ? 3 : 4;
    const std::size_t stride = image.width * channels;
    const std::vector<std::uint8_t> raw = internal::Inflater(compressed).zlib();
    if (raw.size() < image.height * (stride + 1)) throw std::runtime_error("PNG: too little image data");

    std::vector<std::uint8_t> pixels(image.height * stride);
    for (std::size_t y = 0; y < image.height; ++y) {
        const int filter = raw[y * (stride + 1)];
        const std::uint8_t* line = &raw[y * (stride + 1) + 1];
        std::uint8_t* row = &pixels[y * stride];
        const std::uint8_t* above = y > 0 ? &pixels[(y - 1) * stride] : nullptr;
        for (std::size_t x = 0; x < stride; ++x) {
            const int a = x >= channels ? row[x - channels] : 0;
            const int b = above ? above[x] : 0;
            const int c = (above && x >= channels) ? above[x - channels] : 0;
            int predictor = 0;
            switch (filter) {
                case 0:
                    break;
                case 1:
                    predictor = a;
                    break;
                case 2:
                    predictor = b;
                    break;
                case 3:
                    predictor = (a + b) / 2;
                    break;
                case 4: {
                    const int p = a + b - c;
                    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                    predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
                    break;
                }
                default:
                    throw std::runtime_error("PNG: bad filter type");
            }
            row[x] = static_cast<std::uint8_t>(line[x] + predictor);
        }
    }
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    for (std::size_t i = 0; i < static_cast<std::size_t>(image.width) * image.height; ++i) {
        const std::uint8_t* p = &pixels[i * channels];
        std::uint8_t* q = &image.rgba[i * 4];
        if (channels <= 2) {
            q[0] = q[1] = q[2] = p[0];
            q[3] = channels == 2 ? p[1] : 255;
        } else {
            q[0] = p[0];
            q[1] = p[1];
            q[2] = p[2];
            q[3] = channels == 4 ? p[3] : 255;
        }
    }
    return image;
}

}  // namespace cmgp::test
