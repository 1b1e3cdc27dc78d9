#pragma once
// Content hashing for cache keys: SHA-256 (FIPS 180-4, section 6.2) and a HashBuilder that feeds
// typed, length-prefixed values into it, so that a key changes exactly when an input that a
// result depends on changes.
//
// Canonical byte encoding fed by HashBuilder (all integers little-endian):
//   every value starts with a one-byte type tag, so add(1) and add(1.0) differ;
//   double: the IEEE-754 bits as uint64 with -0.0 mapped to +0.0 and every NaN mapped to the
//           single quiet NaN 0x7ff8000000000000 (±inf keep their bits);
//   int64, bool (one byte); string: uint64 length + UTF-8 bytes; bytes: uint64 length + bytes;
//   matrix: rows and cols as uint64, then every coefficient column-major (complex: re, im);
//   PanelMesh: vertex count, vertices (x, y, z), panel count, per panel its 4 vertex indices
//           (-1 for a triangle's 4th), kind and body. The mesh name (free text) is NOT hashed.
// The digest is independent of the machine's endianness and of how the values were computed, as
// long as the doubles are bit-identical.

#include "hydro/bem/solver.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace davit::store {

/// Incremental SHA-256 (FIPS 180-4).
class Sha256 {
public:
    using Digest = std::array<std::uint8_t, 32>;
    Sha256() { reset(); }
    void reset();
    void update(const void* data, std::size_t size);
    void update(std::string_view text) { update(text.data(), text.size()); }
    /// Finishes and returns the digest; the object is reset afterwards.
    Digest finish();

    static Digest digest(std::string_view text);
    /// Lower-case hexadecimal (64 characters).
    static std::string toHex(const Digest& digest);

private:
    void compress(const std::uint8_t* block);
    std::array<std::uint32_t, 8> m_state{};
    std::array<std::uint8_t, 64> m_buffer{};
    std::size_t m_bufferSize = 0;
    std::uint64_t m_totalBytes = 0;
};

/// The canonical bit pattern of a double: -0.0 -> +0.0, every NaN -> 0x7ff8000000000000.
std::uint64_t canonicalDoubleBits(double value);

/// Builds a content key. Typical use:
///   HashBuilder h("panel-solution/v1");
///   h.field("rho").add(rho).field("g").add(g) ...;  std::string key = h.hex();
class HashBuilder {
public:
    /// @param domain names the kind of key and its recipe version; keys of different domains
    /// never collide.
    explicit HashBuilder(std::string_view domain = {});

    /// A field name (hashed as a tagged string): makes the recipe self-describing and keeps
    /// adjacent optional fields apart.
    HashBuilder& field(std::string_view name);
    HashBuilder& add(double value);
    HashBuilder& add(std::int64_t value);
    HashBuilder& add(int value) { return add(static_cast<std::int64_t>(value)); }
    HashBuilder& add(std::size_t value) { return add(static_cast<std::int64_t>(value)); }
    HashBuilder& add(bool value);
    HashBuilder& add(std::string_view text);
    HashBuilder& add(const char* text) { return add(std::string_view(text)); }
    HashBuilder& add(const std::string& text) { return add(std::string_view(text)); }
    HashBuilder& add(std::complex<double> value);
    HashBuilder& add(const std::vector<double>& values);
    /// Any dense real or complex Eigen matrix or vector (shape + column-major coefficients).
    template <typename Derived> HashBuilder& add(const Eigen::MatrixBase<Derived>& matrix)
    {
        using Scalar = typename Derived::Scalar;
        if constexpr (std::is_same_v<Scalar, std::complex<double>>)
            return addComplexMatrix(matrix.eval());
        else
            return addMatrix(matrix.template cast<double>().eval());
    }
    HashBuilder& addMatrix(const Eigen::MatrixXd& matrix);
    HashBuilder& addComplexMatrix(const Eigen::MatrixXcd& matrix);
    HashBuilder& add(const PanelMesh& mesh);
    /// Feeds another key (hex string), e.g. the panel-solution key into a motion key.
    HashBuilder& addKey(std::string_view hexKey);
    /// Raw bytes as they are (tag, uint64 length, the bytes), e.g. a serialised cache blob.
    HashBuilder& addBytes(const void* data, std::size_t size);

    /// The digest so far (the builder can go on being fed).
    Sha256::Digest digest() const;
    std::string hex() const { return Sha256::toHex(digest()); }

private:
    void tag(std::uint8_t t);
    void raw64(std::uint64_t v);
    Sha256 m_sha;
};

/// Version of the panel-solution key recipe; bump when panelSolutionKey() hashes differently.
inline constexpr int kPanelSolutionKeyVersion = 1;

/// Key of a panel solution (radiation + diffraction at every frequency of a run). Hashes, for
/// every body in order: name, the panels that enter the solver in the study frame (WetHull, and
/// Lid when options.useLids; the placement x' = Rz(yaw) x + position is applied here) and the
/// placement itself (it sets the body's reference point, about which its modes are defined);
/// then ρ, g, depth (m, +inf = deep), headings, field points, useLids, useSymmetry,
/// computeLimits, gapDamping and `solverVersion`. The frequencies are NOT hashed: they are the
/// rows stored under the key, so a later run with more frequencies reuses the earlier ones.
std::string panelSolutionKey(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                             double depth, std::string_view solverVersion);

} // namespace davit::store
