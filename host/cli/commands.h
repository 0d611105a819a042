// The vkpeople subcommands register themselves: each host/cli/<name>_command.cpp defines
//   const vkp::cli::CommandRegistration kRegistration("name", add_name_command);
// where add_name_command puts the subcommand and its options on the CLI11 app and returns the
// function that runs it once options are parsed (returning the exit status).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <vkpeople/detections.hpp>

#include "host/backend_factory.h"

namespace vkp::cli {

using CommandRunner = std::function<int()>;
using CommandFactory = std::function<CommandRunner(CLI::App&)>;

struct CommandRegistration {
  CommandRegistration(std::string name, CommandFactory factory);
};

struct RegisteredCommand {
  std::string name;
  CommandFactory factory;
};
// Sorted by name, so --help lists them in a stable order.
std::vector<RegisteredCommand> registered_commands();

// CLI11 reads "nan", "inf" and "" into floating-point options and lets NaN through its ranges, and
// reads "-1" or an overflowing number into unsigned ones as 2^64 - 1. This holds every option of
// `app` and its subcommands, present and to come, to finite numbers and to unsigned values that
// are written without a sign and fit.
void check_numbers(CLI::App& app);

// CLI11's PositiveNumber and NonNegativeNumber, with a message that does not spell out the
// largest double in 300 digits.
CLI::Validator positive_number();
CLI::Validator non_negative_number();

// --backend auto|cpu|vulkan and --device N, as every command that runs kernels takes them.
void add_backend_options(CLI::App* cmd, BackendChoice& choice);

// An output file's path, checked when the options are parsed, before any work: its folder exists
// and can be written, and the path is not a folder ("-", stdout, passes).
CLI::Validator writable_output_file();
// An output image: writable_output_file(), with an extension OpenCV has an encoder for (.png,
// .jpg, ...), so that the picture drawn at the end of the work can be written.
CLI::Validator writable_output_image();
// An output that must be a PNG: writable_output_file() with the extension .png.
CLI::Validator writable_png_file();
// The same for an output folder: it exists and can be written, or it can be made in a folder
// that exists and can be written.
CLI::Validator writable_output_folder();

// The detections file at path, or on stdout for "-".
void write_detections_or_stdout(const std::string& path, const DetectionsFile& file);

// A library message with the parameters it names (DetectorParams::model_path, ...) said as the
// command-line flags that set them (--model, ...).
std::string in_flag_terms(std::string message);

// Sends the library's log to stderr as "vkpeople: MESSAGE" lines (debug messages are dropped).
void log_to_stderr();

}  // namespace vkp::cli
