// vkpeople: people in depth, stereo and thermal images, and where they stand in 3D, on any
// Vulkan GPU or the CPU. The whole public API; see README.md for a first program.
#pragma once
#include <vkpeople/backend.hpp>
#include <vkpeople/detections.hpp>
#include <vkpeople/detector.hpp>
#include <vkpeople/error.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>
#include <vkpeople/io.hpp>
#include <vkpeople/log.hpp>
#include <vkpeople/stereo.hpp>
#include <vkpeople/thermal.hpp>
#include <vkpeople/version.hpp>
