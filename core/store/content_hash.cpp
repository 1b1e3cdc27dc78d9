#include "store/content_hash.h"

#include <bit>
#include <cmath>
#include <cstring>

namespace davit::store {

namespace {

// FIPS 180-4 section 4.2.2: the first 32 bits of the fractional parts of the cube roots of the
// first 64 primes.
constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

// Section 5.3.3: the first 32 bits of the fractional parts of the square roots of the first 8
// primes.
constexpr std::array<std::uint32_t, 8> kInitial = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

constexpr std::uint32_t rotr(std::uint32_t x, int n)
{
    return std::rotr(x, n);
}

enum Tag : std::uint8_t {
    TagDomain = 1,
    TagField = 2,
    TagDouble = 3,
    TagInt = 4,
    TagBool = 5,
    TagString = 6,
    TagComplex = 7,
    TagVector = 8,
    TagMatrix = 9,
    TagComplexMatrix = 10,
    TagMesh = 11,
    TagKey = 12,
    TagPanels = 13,
    TagBytes = 14,
};

} // namespace

void Sha256::reset()
{
    m_state = kInitial;
    m_bufferSize = 0;
    m_totalBytes = 0;
}

void Sha256::compress(const std::uint8_t* block)
{
    // Section 6.2.2.
    std::array<std::uint32_t, 64> w{};
    for (int t = 0; t < 16; ++t)
        w[t] = (std::uint32_t(block[4 * t]) << 24) | (std::uint32_t(block[4 * t + 1]) << 16) |
               (std::uint32_t(block[4 * t + 2]) << 8) | std::uint32_t(block[4 * t + 3]);
    for (int t = 16; t < 64; ++t) {
        const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
        const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
        w[t] = w[t - 16] + s0 + w[t - 7] + s1;
    }
    std::uint32_t a = m_state[0], b = m_state[1], c = m_state[2], d = m_state[3];
    std::uint32_t e = m_state[4], f = m_state[5], g = m_state[6], h = m_state[7];
    for (int t = 0; t < 64; ++t) {
        const std::uint32_t bigS1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
        const std::uint32_t ch = (e & f) ^ (~e & g);
        const std::uint32_t t1 = h + bigS1 + ch + kRound[t] + w[t];
        const std::uint32_t bigS0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
        const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
        const std::uint32_t t2 = bigS0 + maj;
        h = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    m_state[0] += a;
    m_state[1] += b;
    m_state[2] += c;
    m_state[3] += d;
    m_state[4] += e;
    m_state[5] += f;
    m_state[6] += g;
    m_state[7] += h;
}

void Sha256::update(const void* data, std::size_t size)
{
    const auto* p = static_cast<const std::uint8_t*>(data);
    m_totalBytes += size;
    if (m_bufferSize > 0) {
        const std::size_t take = std::min(size, 64 - m_bufferSize);
        std::memcpy(m_buffer.data() + m_bufferSize, p, take);
        m_bufferSize += take;
        p += take;
        size -= take;
        if (m_bufferSize < 64)
            return;
        compress(m_buffer.data());
        m_bufferSize = 0;
    }
    while (size >= 64) {
        compress(p);
        p += 64;
        size -= 64;
    }
    if (size > 0) {
        std::memcpy(m_buffer.data(), p, size);
        m_bufferSize = size;
    }
}

Sha256::Digest Sha256::finish()
{
    // Section 5.1.1: append 1 bit, zeros to 448 mod 512 bits, then the length in bits.
    const std::uint64_t bits = m_totalBytes * 8;
    const std::uint8_t one = 0x80;
    update(&one, 1);
    const std::uint8_t zero = 0;
    while (m_bufferSize != 56)
        update(&zero, 1);
    std::uint8_t length[8];
    for (int i = 0; i < 8; ++i)
        length[i] = static_cast<std::uint8_t>(bits >> (56 - 8 * i));
    update(length, 8);
    Digest out{};
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 4; ++j)
            out[4 * i + j] = static_cast<std::uint8_t>(m_state[i] >> (24 - 8 * j));
    reset();
    return out;
}

Sha256::Digest Sha256::digest(std::string_view text)
{
    Sha256 s;
    s.update(text);
    return s.finish();
}

std::string Sha256::toHex(const Digest& digest)
{
    static const char* hexDigits = "0123456789abcdef";
    std::string s;
    s.reserve(64);
    for (const auto b : digest) {
        s.push_back(hexDigits[b >> 4]);
        s.push_back(hexDigits[b & 15]);
    }
    return s;
}

std::uint64_t canonicalDoubleBits(double value)
{
    if (std::isnan(value))
        return 0x7ff8000000000000ULL;
    if (value == 0.0)
        return 0; // +0.0 and -0.0
    return std::bit_cast<std::uint64_t>(value);
}

// ---- HashBuilder ----------------------------------------------------------------------------

HashBuilder::HashBuilder(std::string_view domain)
{
    tag(TagDomain);
    raw64(domain.size());
    m_sha.update(domain);
}

void HashBuilder::tag(std::uint8_t t)
{
    m_sha.update(&t, 1);
}

void HashBuilder::raw64(std::uint64_t v)
{
    std::uint8_t b[8];
    for (int i = 0; i < 8; ++i)
        b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    m_sha.update(b, 8);
}

HashBuilder& HashBuilder::field(std::string_view name)
{
    tag(TagField);
    raw64(name.size());
    m_sha.update(name);
    return *this;
}

HashBuilder& HashBuilder::add(double value)
{
    tag(TagDouble);
    raw64(canonicalDoubleBits(value));
    return *this;
}

HashBuilder& HashBuilder::add(std::int64_t value)
{
    tag(TagInt);
    raw64(static_cast<std::uint64_t>(value));
    return *this;
}

HashBuilder& HashBuilder::add(bool value)
{
    tag(TagBool);
    const std::uint8_t b = value ? 1 : 0;
    m_sha.update(&b, 1);
    return *this;
}

HashBuilder& HashBuilder::add(std::string_view text)
{
    tag(TagString);
    raw64(text.size());
    m_sha.update(text);
    return *this;
}

HashBuilder& HashBuilder::add(std::complex<double> value)
{
    tag(TagComplex);
    raw64(canonicalDoubleBits(value.real()));
    raw64(canonicalDoubleBits(value.imag()));
    return *this;
}

HashBuilder& HashBuilder::add(const std::vector<double>& values)
{
    tag(TagVector);
    raw64(values.size());
    for (const double v : values)
        raw64(canonicalDoubleBits(v));
    return *this;
}

HashBuilder& HashBuilder::addMatrix(const Eigen::MatrixXd& matrix)
{
    tag(TagMatrix);
    raw64(static_cast<std::uint64_t>(matrix.rows()));
    raw64(static_cast<std::uint64_t>(matrix.cols()));
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
        for (Eigen::Index i = 0; i < matrix.rows(); ++i)
            raw64(canonicalDoubleBits(matrix(i, j)));
    return *this;
}

HashBuilder& HashBuilder::addComplexMatrix(const Eigen::MatrixXcd& matrix)
{
    tag(TagComplexMatrix);
    raw64(static_cast<std::uint64_t>(matrix.rows()));
    raw64(static_cast<std::uint64_t>(matrix.cols()));
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
        for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
            raw64(canonicalDoubleBits(matrix(i, j).real()));
            raw64(canonicalDoubleBits(matrix(i, j).imag()));
        }
    return *this;
}

HashBuilder& HashBuilder::add(const PanelMesh& mesh)
{
    tag(TagMesh);
    raw64(mesh.vertices().size());
    for (const auto& v : mesh.vertices())
        for (int k = 0; k < 3; ++k)
            raw64(canonicalDoubleBits(v[k]));
    raw64(mesh.panels().size());
    for (const auto& p : mesh.panels()) {
        for (const int idx : p.vertices)
            raw64(static_cast<std::uint64_t>(static_cast<std::int64_t>(idx)));
        tag(static_cast<std::uint8_t>(p.kind));
        raw64(static_cast<std::uint64_t>(static_cast<std::int64_t>(p.body)));
    }
    return *this;
}

HashBuilder& HashBuilder::addKey(std::string_view hexKey)
{
    tag(TagKey);
    raw64(hexKey.size());
    m_sha.update(hexKey);
    return *this;
}

HashBuilder& HashBuilder::addBytes(const void* data, std::size_t size)
{
    tag(TagBytes);
    raw64(size);
    m_sha.update(data, size);
    return *this;
}

Sha256::Digest HashBuilder::digest() const
{
    Sha256 copy = m_sha;
    return copy.finish();
}

std::string panelSolutionKey(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                             double depth, std::string_view solverVersion)
{
    HashBuilder h("davit/panel-solution/v" + std::to_string(kPanelSolutionKeyVersion));
    h.field("bodies").add(bodies.size());
    for (const auto& body : bodies) {
        h.field("name").add(body.name);
        h.field("position").add(body.position).field("yaw").add(body.yaw);
        const double c = std::cos(body.yaw), s = std::sin(body.yaw);
        const auto& mesh = body.mesh;
        // The positioned panels that enter the solver, each as its kind and corners.
        std::int64_t used = 0;
        for (const auto& p : mesh.panels())
            if (p.kind == PanelKind::WetHull || (options.useLids && p.kind == PanelKind::Lid))
                ++used;
        h.field("panels").add(used);
        for (const auto& p : mesh.panels()) {
            if (!(p.kind == PanelKind::WetHull || (options.useLids && p.kind == PanelKind::Lid)))
                continue;
            h.add(static_cast<std::int64_t>(p.kind)).add(p.nVertices());
            for (int k = 0; k < p.nVertices(); ++k) {
                const Eigen::Vector3d& v = mesh.vertex(p.vertices[static_cast<std::size_t>(k)]);
                const Eigen::Vector3d x(c * v.x() - s * v.y() + body.position.x(),
                                        s * v.x() + c * v.y() + body.position.y(),
                                        v.z() + body.position.z());
                h.add(x);
            }
        }
    }
    h.field("rho").add(options.rho).field("g").add(options.g).field("depth").add(depth);
    h.field("headings").add(options.headings);
    h.field("fieldPoints").add(options.fieldPoints.size());
    for (const auto& p : options.fieldPoints)
        h.add(p);
    h.field("useLids").add(options.useLids).field("useSymmetry").add(options.useSymmetry);
    h.field("computeLimits").add(options.computeLimits);
    h.field("gapDamping").add(options.gapDamping);
    if (options.gapDamping > 0.0) // keys of runs without a lid stay as they were
        h.field("gapWidth").add(options.gapWidth).field("gapPanelSize").add(options.gapPanelSize);
    if (!options.velocityPoints.empty()) {
        h.field("velocityPoints").add(options.velocityPoints.size());
        for (const auto& p : options.velocityPoints)
            h.add(p);
    }
    h.field("solverVersion").add(solverVersion);
    return h.hex();
}

} // namespace davit::store
