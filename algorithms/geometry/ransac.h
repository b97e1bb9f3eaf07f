#pragma once
// The one RANSAC engine of WeldBench (algorithms/geometry/README.md). Every
// RANSAC of the code base (the plane and shape stages, the T-joint's plates,
// the UCS cone blocks, the mesh planner's bars) runs its hypotheses through
// Ransac<Model>::search and keeps only what is its own: how a minimal sample
// becomes a model (geometry/*_model.h) and how a model is scored on the
// call site's points (a fixed random subset as structure-of-arrays, MSAC
// with a normal check, ...). What the engine does:
//   - draws each hypothesis from a seeded generator (RansacRng, or any
//     generator with a drawIndex overload), so a seed gives the same model;
//   - keeps the best `candidates` hypotheses by their score on the subset
//     (a higher value is better: an inlier count, an MSAC sum, minus a cost);
//   - stops early: after each new best, the iterations needed for
//     `confidence` of one all-inlier minimal sample (w^k, w the inlier
//     fraction of the subset) bound the loop, never below minIterations;
//   - lets the score stop early when it can no longer beat the worst kept
//     candidate (the bound it is given);
// and, around the search, re-scores the kept candidates on every point
// (bestOf), refits the winner by least squares (refine) and extracts
// several models in a row, each from the points the earlier ones left
// (fitInRow).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/progress.h"
#include "algorithms/geometry/ransac_rng.h"

namespace wb::geometry {

// A uniform index in [0, n) from each generator the call sites seed.
inline std::size_t drawIndex(RansacRng& rng, std::size_t n) { return rng.below(std::uint32_t(n)); }
// std::mt19937_64 (the UCS cone fit and the bar fit keep the sequence their
// results were recorded with); our own reduction, as the standard
// distributions are not specified bit for bit.
inline std::size_t drawIndex(std::mt19937_64& rng, std::size_t n) { return std::size_t(rng() % n); }

// k indices in [0, m) into idx; false when two coincide (the hypothesis is
// dropped, and counts as an iteration).
template <typename Rng>
bool drawSample(Rng& rng, std::size_t m, int k, std::uint32_t* idx) {
  bool distinct = true;
  for (int q = 0; q < k; ++q) {
    idx[q] = std::uint32_t(drawIndex(rng, m));
    for (int e = 0; e < q; ++e) distinct = distinct && idx[e] != idx[q];
  }
  return distinct;
}

// The scoring subset: m positions into n items, all of them in order when
// m == n, else drawn with replacement.
template <typename Rng>
std::vector<std::uint32_t> drawSubset(Rng& rng, std::size_t n, std::size_t m) {
  std::vector<std::uint32_t> out(m);
  for (std::size_t s = 0; s < m; ++s) out[s] = std::uint32_t(m == n ? s : drawIndex(rng, n));
  return out;
}

struct RansacOptions {
  int maxIterations = 1000;       // hypotheses drawn at most (rejected samples count)
  int minIterations = 0;          // the early stop never ends the search before this many
  double confidence = 0.999;      // of one all-inlier sample, for the early stop; <= 0: no early stop
  double minGoodProbability = 0;  // a best whose w^k is not above this leaves the bound as it is
  int sampleSize = 3;             // points in a minimal sample (k of the stopping rule)
  int candidates = 1;             // best hypotheses kept for re-scoring on every point
  unsigned cancelMask = 255;      // progress.checkCancelled() every cancelMask + 1 iterations
};

// A hypothesis' score on the subset. value: higher is better; inliers: its
// inlier count there, for the stopping rule.
struct RansacScore {
  double value = -std::numeric_limits<double>::infinity();
  std::size_t inliers = 0;
};

template <typename Model>
struct RansacCandidate {
  Model model;
  RansacScore score;
};

template <typename Model>
struct RansacSearch {
  std::vector<RansacCandidate<Model>> best;  // by descending score, at most `candidates`
  int iterations = 0;                        // hypotheses drawn
  bool empty() const { return best.empty(); }
};

template <typename Model>
class Ransac {
 public:
  explicit Ransac(const RansacOptions& options) : options_(options) {}

  // The hypothesis loop. subsetSize: the points a score counts over (the
  // inlier fraction of the stopping rule). hypothesise(rng, emit) draws one
  // minimal sample and calls emit(model) for each model it gives (none for
  // a degenerate sample, two for the two circles of a given radius through
  // two points); score(model, bound) scores one on the subset and may give
  // up as soon as its value cannot exceed `bound` (the worst kept
  // candidate's; -inf while fewer are kept).
  template <typename Rng, typename Hypothesise, typename Score>
  RansacSearch<Model> search(Rng& rng, std::size_t subsetSize, Hypothesise&& hypothesise, Score&& score,
                             Progress& progress = Progress::none()) const {
    const RansacOptions& o = options_;
    RansacSearch<Model> out;
    auto& best = out.best;
    const std::size_t keep = std::size_t(std::max(o.candidates, 1));
    best.reserve(keep + 1);
    const bool adaptive = o.confidence > 0;
    const double logFail = adaptive ? std::log(1.0 - std::clamp(o.confidence, 0.5, 0.999999)) : 0.0;
    const long long maxIt = std::max(o.maxIterations, 0);
    long long needed = maxIt;
    long long it = 0;
    for (; it < needed; ++it) {
      if ((std::uint64_t(it) & o.cancelMask) == 0) progress.checkCancelled();
      hypothesise(rng, [&](const Model& model) {
        const double bound = best.size() == keep ? best.back().score.value : -std::numeric_limits<double>::infinity();
        const RansacScore s = score(model, bound);
        if (best.size() == keep && s.value <= best.back().score.value) return;
        auto pos = std::find_if(best.begin(), best.end(),
                                [&](const RansacCandidate<Model>& c) { return c.score.value < s.value; });
        const bool newBest = pos == best.begin();
        best.insert(pos, RansacCandidate<Model>{model, s});
        if (best.size() > keep) best.pop_back();
        if (newBest && adaptive) needed = iterationsNeeded(s.inliers, subsetSize, it, needed, logFail);
      });
    }
    out.iterations = int(it);
    return out;
  }

 private:
  // The standard RANSAC bound after a new best with `inliers` of `m`.
  long long iterationsNeeded(std::size_t inliers, std::size_t m, long long it, long long needed, double logFail) const {
    const RansacOptions& o = options_;
    const double w = m > 0 ? double(inliers) / double(m) : 0.0;
    const double pGood = std::pow(w, o.sampleSize);
    long long n = needed;
    if (pGood >= 1.0)
      n = std::min<long long>(needed, it + 1);
    else if (pGood > o.minGoodProbability)
      n = std::min<long long>(o.maxIterations, (long long)std::ceil(logFail / std::log1p(-pGood)));
    else
      return needed;
    return std::min<long long>(o.maxIterations, std::max<long long>(n, o.minIterations));
  }

  RansacOptions options_;
};

// The position of the highest of `scores` (the first of equal ones): which
// kept candidate wins once re-scored on every point.
template <typename T>
std::size_t bestOf(const std::vector<T>& scores) {
  return std::size_t(std::max_element(scores.begin(), scores.end()) - scores.begin());
}

// Least-squares refits of a model on its inliers; each refit can admit new
// inliers. step(current, next) computes the next model: Stop (no refit:
// degenerate, out of range; the current model stays), Continue, or Converged
// (next is taken and the rounds end). Returns the rounds whose model was taken.
enum class RefitStep { Stop, Continue, Converged };
template <typename Model, typename Step>
int refine(Model& model, int rounds, Step&& step) {
  int taken = 0;
  for (int r = 0; r < rounds; ++r) {
    Model next = model;
    const RefitStep s = step(const_cast<const Model&>(model), next);
    if (s == RefitStep::Stop) break;
    model = next;
    ++taken;
    if (s == RefitStep::Converged) break;
  }
  return taken;
}

// Several models in a row, each from the points the earlier ones left.
// fitOne(q) fits the q-th model and takes its inliers out of the points;
// false ends the search (too few points left, too few inliers). The first
// model's InputError reaches the caller (no model at all); a later one's
// only ends the search (the rest holds no further model). Returns the
// number of models taken.
template <typename FitOne>
int fitInRow(int maxModels, FitOne&& fitOne) {
  int q = 0;
  for (; q < maxModels; ++q) {
    if (q == 0) {
      if (!fitOne(q)) break;
      continue;
    }
    try {
      if (!fitOne(q)) break;
    } catch (const InputError&) {
      break;
    }
  }
  return q;
}

}  // namespace wb::geometry
