#include "obj_parallel_read.h"

#include "obj_tokens.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cstring>

namespace texmap {
namespace {

enum Kind { kNone, kV, kVt, kVn, kF, kOther };

// One line [p, eol) trimmed; its keyword.
struct Line {
  const char* q;   // after the keyword
  const char* le;  // end, trailing spaces removed
  Kind kind;
};

inline Line classify(const char* p, const char* eol) {
  const char* q = p;
  while (q < eol && obj_is_space(*q)) ++q;
  const char* le = eol;
  while (le > q && obj_is_space(le[-1])) --le;
  if (q >= le || *q == '#') return {q, le, kNone};
  const char* kw = q;
  while (q < le && !obj_is_space(*q)) ++q;
  const size_t n = static_cast<size_t>(q - kw);
  Kind k = kOther;
  if (n == 1 && kw[0] == 'v') k = kV;
  else if (n == 2 && kw[0] == 'v' && kw[1] == 't') k = kVt;
  else if (n == 2 && kw[0] == 'v' && kw[1] == 'n') k = kVn;
  else if (n == 1 && kw[0] == 'f') k = kF;
  return {q, le, k};
}

struct Counts {
  size_t v = 0, vt = 0, vn = 0, f = 0, corners = 0;
  // Some face corner may have a UV index (a character other than '/' right after its first '/'), a normal index (a
  // second '/'): only then is the array of such indices made. (The parse checks it found none where none were seen.)
  bool uv_index = false, normal_index = false;
};

// The corners of an f line's [q, le) (after its keyword), and whether one has a UV index or a normal index, exactly
// as the byte loop in the count below finds them, from bit masks of 64 bytes at once: a corner is a run of non-space
// bytes; a corner's first '/' followed on the line by a byte other than '/' and a space means a UV index, a second
// '/' in one corner a normal index. False (the byte loop's turn) for a line of more than 64 bytes, or one that starts
// within 64 bytes of the text's end (the loads would pass it). Why: the count pass read each face line byte by byte,
// a third of the parallel read's time on a 2M-triangle file (22 of 72 ms on two threads).
inline bool count_corners_by_masks(const char* q, const char* le, const char* text_end, Counts& k) {
#if defined(__SSE2__)
  const size_t len = static_cast<size_t>(le - q);
  if (len > 64 || text_end - q < 64) return false;
  uint64_t space = 0, slash = 0;
  const __m128i sp = _mm_set1_epi8(' '), tab = _mm_set1_epi8('\t'), cr = _mm_set1_epi8('\r'), sl = _mm_set1_epi8('/');
  for (int i = 0; i < 4; ++i) {
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q + 16 * i));
    const __m128i s = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(b, sp), _mm_cmpeq_epi8(b, tab)), _mm_cmpeq_epi8(b, cr));
    space |= static_cast<uint64_t>(static_cast<uint32_t>(_mm_movemask_epi8(s))) << (16 * i);
    slash |= static_cast<uint64_t>(static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(b, sl)))) << (16 * i);
  }
  const uint64_t in_line = len == 64 ? ~uint64_t(0) : (uint64_t(1) << len) - 1;
  const uint64_t word = ~space & in_line;
  k.corners += static_cast<size_t>(__builtin_popcountll(word & ~(word << 1)));  // the first byte of each run
  slash &= in_line;
  if (k.uv_index && k.normal_index) return true;
  const uint64_t slashes = slash;
  int prev = -1;  // the line's previous '/'
  while (slash != 0) {
    const int i = __builtin_ctzll(slash);
    slash &= slash - 1;
    if (prev >= 0 && ((space >> prev) & ((uint64_t(1) << (i - prev)) - 1)) == 0) {
      k.normal_index = true;  // no space since the previous '/': the same corner's second
    } else if (i + 1 < static_cast<int>(len) && ((slashes | space) >> (i + 1) & 1) == 0) {
      k.uv_index = true;  // a corner's first '/', a byte other than '/' and a space after it
    }
    prev = i;
  }
  return true;
#else
  (void)q, (void)le, (void)text_end, (void)k;
  return false;
#endif
}

}  // namespace

bool parse_obj_geometry_parallel(std::string_view data, size_t chunk_bytes, MeshSoup& out) {
  const char* const begin = data.data();
  const char* const end = begin + data.size();
  // Chunks end just after a '\n' (the last at the end of the text).
  std::vector<const char*> cut{begin};
  chunk_bytes = std::max<size_t>(chunk_bytes, 1);
  for (const char* p = begin; p < end;) {
    const char* target = p + std::min<size_t>(chunk_bytes, static_cast<size_t>(end - p));
    if (target >= end) {
      p = end;
    } else {
      const char* nl = static_cast<const char*>(memchr(target - 1, '\n', static_cast<size_t>(end - target + 1)));
      p = nl ? nl + 1 : end;
    }
    cut.push_back(p);
  }
  const size_t nc = cut.size() - 1;
  std::vector<Counts> counts(nc);
  std::atomic<bool> simple{true};
  tbb::parallel_for(size_t(0), nc, [&](size_t c) {
    Counts k;
    if (memchr(cut[c], '\0', static_cast<size_t>(cut[c + 1] - cut[c])) != nullptr) simple = false;  // not text
    for (const char* p = cut[c]; p < cut[c + 1] && simple.load(std::memory_order_relaxed);) {
      const char* eol = obj_line_end(p, cut[c + 1]);
      const Line l = classify(p, eol);
      p = eol + 1;
      switch (l.kind) {
        case kNone: break;
        case kV: ++k.v; break;
        case kVt: ++k.vt; break;
        case kVn: ++k.vn; break;
        case kF: {
          ++k.f;
          if (count_corners_by_masks(l.q, l.le, end, k)) break;
          // Corners: the runs of non-space characters after the keyword.
          for (const char* q = l.q; q < l.le;) {
            while (q < l.le && obj_is_space(*q)) ++q;
            if (q >= l.le) break;
            ++k.corners;
            int slashes = 0;
            for (; q < l.le && !obj_is_space(*q); ++q) {
              if (*q != '/') continue;
              if (slashes++ == 0 && q + 1 < l.le && q[1] != '/' && !obj_is_space(q[1])) k.uv_index = true;
            }
            if (slashes >= 2) k.normal_index = true;
          }
          break;
        }
        case kOther: simple = false; break;
      }
    }
    counts[c] = k;
  });
  if (!simple) return false;
  // Where each chunk's elements go.
  std::vector<Counts> base(nc + 1);
  for (size_t c = 0; c < nc; ++c) {
    base[c + 1].v = base[c].v + counts[c].v, base[c + 1].vt = base[c].vt + counts[c].vt;
    base[c + 1].vn = base[c].vn + counts[c].vn, base[c + 1].f = base[c].f + counts[c].f;
    base[c + 1].corners = base[c].corners + counts[c].corners;
    base[c + 1].uv_index = base[c].uv_index || counts[c].uv_index;
    base[c + 1].normal_index = base[c].normal_index || counts[c].normal_index;
  }
  const Counts& total = base[nc];
  if (total.corners >= (size_t(1) << 32) || total.f >= (size_t(1) << 32)) return false;  // (offsets are 32-bit)
  MeshSoup s;
  s.file = out.file;
  s.index_base = 1;
  s.positions.reserve(total.v + kRoomVertices);  // (they become the mesh's points: mesh.h)
  s.positions.resize(total.v);
  s.uv_pool.resize(total.vt);
  s.normal_pool.resize(total.vn);
  s.face_offsets.assign(total.f + 1, 0);
  s.corner_vertex.resize(total.corners);
  // (every element written by the parse below, in parallel: on a 2M-triangle file with UVs the serial fill of both
  // with -1 was 96 MB first touched on one thread, and the normals' half of it made for a file that has none)
  BulkVector<int64_t> cuv(total.uv_index ? total.corners : 0), cn(total.normal_index ? total.corners : 0);
  std::atomic<bool> ok{true}, any_uv{false}, any_n{false};
  tbb::parallel_for(size_t(0), nc, [&](size_t c) {
    size_t v = base[c].v, vt = base[c].vt, vn = base[c].vn, f = base[c].f, k = base[c].corners;
    bool uv_here = false, n_here = false;
    for (const char* p = cut[c]; p < cut[c + 1] && ok.load(std::memory_order_relaxed);) {
      const char* eol = obj_line_end(p, cut[c + 1]);
      Line l = classify(p, eol);
      p = eol + 1;
      const char* q = l.q;
      double x[3] = {0, 0, 0};
      int n = 0;
      switch (l.kind) {
        case kNone: break;
        case kV:  // exactly three numbers (w and colours: the serial reader)
          while (n < 3 && parse_number(q, l.le, x[n])) ++n;
          while (q < l.le && obj_is_space(*q)) ++q;
          if (n != 3 || q != l.le) ok = false;
          else s.positions[v++] = Vec3d(x[0], x[1], x[2]);
          break;
        case kVt:
          while (n < 3 && parse_number(q, l.le, x[n])) ++n;
          while (q < l.le && obj_is_space(*q)) ++q;
          if (n < 1 || q != l.le) ok = false;
          else s.uv_pool[vt++] = Vec2d(x[0], x[1]);
          break;
        case kVn:
          while (n < 3 && parse_number(q, l.le, x[n])) ++n;
          while (q < l.le && obj_is_space(*q)) ++q;
          if (n != 3 || q != l.le) ok = false;
          else s.normal_pool[vn++] = Vec3d(x[0], x[1], x[2]);
          break;
        case kF: {
          const size_t pools[3] = {v, vt, vn};  // defined so far, as the serial reader counts them
          while (true) {
            while (q < l.le && obj_is_space(*q)) ++q;
            if (q >= l.le) break;
            long long idx[3] = {0, 0, 0};
            bool has[3];
            if (!parse_obj_corner(q, l.le, idx, has)) {
              ok = false;
              break;
            }
            int64_t resolved[3] = {-1, -1, -1};
            for (int i = 0; i < 3; ++i) {
              if (!has[i]) continue;
              if (idx[i] == 0 || (idx[i] < 0 && idx[i] < -static_cast<long long>(pools[i]))) ok = false;
              resolved[i] = idx[i] < 0 ? static_cast<int64_t>(pools[i]) + idx[i] : idx[i] - 1;
            }
            if ((has[1] && cuv.empty()) || (has[2] && cn.empty())) ok = false;  // an index the count did not see
            if (!ok) break;
            s.corner_vertex[k] = resolved[0];
            if (!cuv.empty()) cuv[k] = resolved[1];  // (-1 when absent)
            if (!cn.empty()) cn[k] = resolved[2];
            uv_here |= has[1], n_here |= has[2];
            ++k;
          }
          s.face_offsets[++f] = static_cast<uint32_t>(k);
          break;
        }
        case kOther: ok = false; break;
      }
    }
    // The corners counted (runs of non-space characters) are the corners parsed unless the parser read one across a
    // space ("2/ 2" is one corner to it, the number after the space its UV index): then the serial reader's turn.
    if (k != base[c + 1].corners) ok = false;
    if (uv_here) any_uv = true;
    if (n_here) any_n = true;
  });
  if (!ok) return false;
  if (any_uv) s.corner_uv = std::move(cuv);
  if (any_n) s.corner_normal = std::move(cn);
  s.locate_line = std::move(out.locate_line);
  out = std::move(s);
  return true;
}

}  // namespace texmap
