// Training of the thermal person model (engine/thermal/thermal_model.h): the filter bank of seed
// 002 (eq. 44) learned from the values of labelled person pixels against the rest, then the blob
// rules chosen by the best F1 (IoU >= 0.3) of the detector on the same images.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/io.hpp>

#include "engine/kernels/backend.h"
#include "engine/thermal/thermal_model.h"
#include "eval/thermal_boxes.h"

namespace vkp::thermal {

struct LabelledImage {
  ThermalImage image;
  std::vector<uint8_t> person;  // 1 where the pixel is a person's, per pixel
  ThermalTruthImage truth;      // the people's boxes, for choosing the rules
};

// The thermal frames of a simulated dataset with their person labels (every frame_step-th frame):
// people are the labels' boxes; a person showing fewer than min_pixels pixels is an ignore region.
std::vector<LabelledImage> dataset_images(const SimDataset& d, int frame_step);

// The annotated images of a persons.json (read_thermal_truth), person pixels = inside their boxes.
std::vector<LabelledImage> annotated_images(const std::string& truth_path, const std::vector<ThermalTruthImage>& truth);

// The bank: the person pixels' values split into `filters` groups (1D k-means); each group a
// clipped Gaussian at its mean, clipped at two deviations, whose top and lift are 255 x the share
// of person pixels among all pixels of those values near its centre and near its clip.
std::vector<ThermalFilter> learn_bank(const std::vector<LabelledImage>& images, int filters, nlohmann::json* report);

// The rules with the best F1 of warm_people on the images (filtered by bank on backend).
BlobRules choose_rules(Backend& backend, const std::vector<LabelledImage>& images,
                       const std::vector<ThermalFilter>& bank, nlohmann::json* report);

// The bank of `filters` filters, then the rules.
Part train_part(Backend& backend, const std::vector<LabelledImage>& images, int filters, nlohmann::json* report,
                std::ostream* log);

}  // namespace vkp::thermal
