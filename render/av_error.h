// libav's error codes as text, for messages. Internal to render/.
#pragma once

extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace finwing::render {

inline std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

}  // namespace finwing::render
