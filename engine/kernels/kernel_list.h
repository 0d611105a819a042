// Every kernel of Backend (engine/kernels/backend.h), once: its name and the parameters of its
// protected run_<name>, from which Backend's pure virtual hooks and each backend's overrides
// are declared:
//
//   class Backend      { protected: VKP_KERNELS(VKP_KERNEL_RUN_PURE) };
//   class CpuBackend   { protected: VKP_KERNELS(VKP_KERNEL_RUN_OVERRIDE) };   // and VulkanBackend
//
// An X-macro list rather than an interface per kernel family: Backend stays one class with one
// vtable that detectors hold as one Backend&, and a signature is written once instead of once
// per class. Family interfaces would still spell every signature in the interface and again in
// each backend's override, and make Backend inherit from all of them. With the list, a backend
// whose run_<name> definition disagrees with it fails to compile (no such member) and one that
// leaves it out fails to link.
//
// The public kernel methods (argument checks, documentation, default arguments) stay written
// out in backend.h; their checks live in engine/kernels/backend*.cpp. The list is expanded inside
// the classes, where Buffer and every family's parameter types are declared (backend.h includes
// the family headers).
#pragma once

#define VKP_KERNELS(X)                                                                                   \
  X(depth_quantize, (const Buffer& depth, Buffer& bins, const DepthQuantizeParams& params))              \
  X(integral_histogram, (const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape))     \
  X(rect_histogram, (const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects,   \
                     int count, Buffer& counts))                                                         \
  X(rdsf_score, (const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,     \
                 const Buffer& weak, const rdsf::ScoreParams& params, Buffer& scores))                   \
  /* RDSF training: the exhaustive feature search */                                                   \
  X(rdsf_pair_bins, (const Buffer& q, const Buffer& pairs, const Buffer& labels, Buffer& codes,          \
                     const rdsf::PairBinsParams& params))                                                \
  X(rdsf_bin_weights, (const Buffer& codes, const Buffer& weights, Buffer& sums,                         \
                       const rdsf::BinWeightsParams& params))                                            \
  X(copy_buffer, (const Buffer& src, Buffer& dst, size_t bytes))                                         \
  /* stereo: census transform and semi-global matching */                                               \
  X(census_transform, (const Buffer& image, Buffer& codes, const ImageShape& shape))                     \
  X(sgm_cost, (const Buffer& census_left, const Buffer& census_right, Buffer& cost,                      \
               const SgmCostParams& params))                                                             \
  X(sgm_aggregate, (const Buffer& cost, Buffer& sum, const SgmAggregateParams& params))                  \
  X(sgm_select, (const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& params))         \
  /* stereo: block matching, left-right check, disparity to depth */                                    \
  X(stereo_prefilter, (const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap))         \
  X(block_match, (const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,        \
                  const BlockMatchParams& params))                                                       \
  X(disparity_lr_check, (const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,  \
                         int max_diff16))                                                                \
  X(disparity_to_depth, (const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& params))  \
  /* background model and foreground masks */                                                           \
  X(background_classify, (const Buffer& image, const Buffer& state, const BackgroundKernelParams& p,     \
                          Buffer& labels))                                                               \
  X(background_update, (const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p,      \
                        Buffer& state))                                                                  \
  X(mask_morphology, (const Buffer& src, const MorphologyParams& p, Buffer& dst))                        \
  X(mask_despeckle, (const Buffer& src, const DespeckleParams& p, Buffer& dst))                          \
  /* Y-D plane and scale-adaptive filter */                                                             \
  X(yd_histogram, (const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,           \
                   const YdPlaneShape& plane, Buffer& histogram))                                        \
  X(scale_adaptive_filter, (const Buffer& histogram, const Buffer& taps, size_t tap_words,               \
                            const YdPlaneShape& plane, Buffer& psi, Buffer& psi_hat))                    \
  /* plan-view density image */                                                                          \
  X(plan_view_density, (const Buffer& depth, const PlanViewParams& params, Buffer& density))            \
  /* depth slices */                                                                                     \
  X(depth_slice_codes, (const Buffer& depth, Buffer& codes, const DepthSliceParams& params))             \
  X(slice_histogram, (const Buffer& codes, const ImageShape& image, Buffer& histogram))                  \
  X(slice_masks, (const Buffer& codes, const ImageShape& image, std::span<const SliceRange> slices,      \
                  Buffer& masks))                                                                        \
  /* gradient templates and asc descriptors */                                                          \
  X(edge_gradients, (const Buffer& image, const Buffer* mask, Buffer& vertical, Buffer& horizontal,        \
                     const ImageShape& shape))                                                           \
  X(integral_image, (const Buffer& plane, Buffer& integral, const IntegralImageParams& params))          \
  X(template_scores, (const Buffer& gradient_integral, const Buffer& mask_integral,                      \
                      const Buffer& horizontal, const Buffer& windows, const Buffer& templates,          \
                      const Buffer& codebook, const TemplateScoreParams& params, Buffer& scores))    \
  /* thermal filter bank */                                                                              \
  X(thermal_filter, (const Buffer& image, const Buffer& bank, const ThermalFilterParams& params,        \
                     Buffer& response))                                                                  \
  /* stereo segments (seed 002): floor removal and segment cut-out */                                   \
  X(disparity_floor_cut, (const Buffer& disparity, const DisparityFloorCutParams& params, Buffer& out))  \
  X(disparity_segment_cut, (const Buffer& disparity, const Buffer& segments,                             \
                            const DisparitySegmentCutParams& params, Buffer& labels, Buffer& rest))

#define VKP_KERNEL_RUN_PURE(name, params) virtual void run_##name params = 0;
#define VKP_KERNEL_RUN_OVERRIDE(name, params) void run_##name params override;
