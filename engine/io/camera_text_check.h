// What a camera file's text must look like before OpenCV's FileStorage parser may see it. That
// parser trusts its input: it overflows the stack on deep nesting, loops forever or reads past its
// buffer after a YAML document that ends before the file does, and miscounts lengths after a NUL
// byte, and keeps only the low 32 bits of a whole number too large for an int. A camera file is a
// small text map of keys, so these shapes are refused first.
#pragma once
#include <string>

namespace vkp {

// "" when the text may be parsed, else why not (one line, naming the line where there is one).
std::string camera_text_problem(const std::string& text);

}  // namespace vkp
