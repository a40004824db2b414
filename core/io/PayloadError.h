#pragma once
// What the decoders of core/io throw: a reason without the file name, which
// loadProject adds when it turns this into a ProjectFormatError.

#include <stdexcept>

namespace sf::io {

class PayloadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace sf::io
