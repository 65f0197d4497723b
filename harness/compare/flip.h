#pragma once
// LDR-FLIP: Andersson, Nilsson, Akenine-Moeller, Oskarsson, Astrom, Fairchild,
// "FLIP: A Difference Evaluator for Alternating Images", HPG 2020 (Proc. ACM
// Comput. Graph. Interact. Tech. 3(2)). Written here from the paper because no
// FLIP implementation is packaged in Debian, and checked step by step against
// the constants and steps of NVIDIA's reference C++ code for the paper (the
// same colour space, CSFs, kernel sizes and normalisations, remapping, feature
// detectors and clamp-to-edge borders; differences are noted where they are).
//
// The error a viewer perceives when flipping between two images at a given
// viewing distance: a colour pipeline (CSF-filtered YyCxCz, Hunt-adjusted
// L*a*b*, HyAB distance, remapped to [0,1]) and a feature pipeline (edges and
// points on luminance), combined per pixel as dE = dEc^(1 - dEf).
//
// Inputs are display values in [0,1] (the renders are display-referred), read
// as sRGB-encoded; values outside [0,1] are clamped and NaN reads as 0.
//
// Alpha: FLIP sees colour only. Channel 3 is ignored: not composited over a
// background, not multiplied in; the colour channels are taken as they are
// stored (straight alpha, harness/image_io/image_io.h), so two pixels of the
// same colour and different alpha have FLIP 0, and a fully transparent pixel
// counts with the colour it stores. NVIDIA's tool does the same (it loads
// PNGs as three channels, dropping alpha). Alpha differences are the pass
// rule's to catch (image_compare.h compares alpha as a channel), and whoever
// wants FLIP of what a viewer sees over a background composites first.
// Grey images (1 channel) are read as R = G = B. The metric is symmetric in its two arguments: both pipelines
// compare the images through absolute differences (HyAB, and |magnitude_ref -
// magnitude_test| of the feature responses).

#include <vector>

#include "harness/image/image.h"

namespace gooch::compare {

struct FlipOptions {
  // Pixels per degree of visual angle: a 0.7 m wide, 3840 px monitor seen
  // from 0.7 m, the paper's default observer, as the reference code computes
  // it (distance * pixels / width * pi / 180 = 67.02, usually quoted as 67).
  double pixels_per_degree = 0.7 * (3840.0 / 0.7) * (3.14159265358979323846 / 180.0);
};

// Per-pixel FLIP in [0,1] as a ONE-channel image (channels == 1) of the
// images' size. Throws std::invalid_argument when the sizes differ or
// pixels_per_degree is not positive.
ImageF flip_error_map(const ImageF& test, const ImageF& reference, const FlipOptions& options = {});

// Mean of channel 0 of a FLIP map (0 for an empty map).
double flip_mean(const ImageF& map);

// The paper's weighted percentile: each value weighs as much as it is large
// (the paper's weighted histogram, bin counts times bin values), so the
// p-th weighted percentile is the smallest value v such that the values <= v
// hold at least p percent of the map's total error. p in [0,100]; 0 for a
// map with no error. Computed exactly from the sorted values; NVIDIA's
// reference code estimates the same quantity from a 100-bin histogram of
// [0,1] (each bin weighted by its centre, interpolating linearly inside the
// bin), so the two agree to about a bin width (0.01), not digit for digit.
double flip_weighted_percentile(const ImageF& map, double p);
// The same for several p at once (one sort), in the order of `ps`.
std::vector<double> flip_weighted_percentiles(const ImageF& map, const std::vector<double>& ps);

// matplotlib's magma colour map applied to channel 0 (clamped to [0,1]; NaN
// reads as 1): RGBA, alpha 1, 256 entries, entry floor(255 v) as in the
// reference code.
ImageF magma(const ImageF& map);
// The same as 8-bit RGB, the image written as the map's PNG: each entry is
// the float table's colour rounded as to_8bit rounds it, so
// magma_8bit(map) is to_8bit(magma(map)) without its alpha, built without the
// 16 bytes a pixel of float RGBA (its page faults cost more than the lookup).
Image8 magma_8bit(const ImageF& map);

// The parts of the colour pipeline, for tests that derive values by hand.
namespace flip_detail {
// Pixels of the CSF kernel's half width: ceil(3 sqrt(b_max / (2 pi^2)) ppd).
int csf_radius(double pixels_per_degree);
// The feature filters' standard deviation in pixels: 0.5 * 0.082 deg * ppd.
double feature_sigma(double pixels_per_degree);
}  // namespace flip_detail

}  // namespace gooch::compare
