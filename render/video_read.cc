// Reading MP4 files back: joining segments by stream copy, and what a file
// holds, decoded.
#include "render/video.h"

#include <cstring>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "assets/output_file.h"
#include "render/av_error.h"
#include "render/error.h"

namespace finwing::render {
namespace {

// One part being read, closed on every path out.
struct Input {
  AVFormatContext* format = nullptr;
  ~Input() { avformat_close_input(&format); }
};

bool SameExtradata(const AVCodecParameters* a, const AVCodecParameters* b) {
  return a->extradata_size == b->extradata_size &&
         std::memcmp(a->extradata, b->extradata, a->extradata_size) == 0 &&
         a->width == b->width && a->height == b->height &&
         a->codec_id == b->codec_id;
}

}  // namespace

void JoinVideos(const std::vector<std::string>& parts, const std::string& path,
                double fps) {
  if (parts.empty()) throw RenderError("--video " + path + ": no frames");
  const std::string what = "--video " + path;
  auto check = [&](int code, const std::string& step) {
    if (code < 0) {
      throw RenderError(what + ": " + step + " failed (" + AvError(code) + ")");
    }
  };
  assets::OutputFile file(path, "--video");
  struct Output {
    AVFormatContext* format = nullptr;
    AVPacket* packet = av_packet_alloc();
    ~Output() {
      av_packet_free(&packet);
      // cppcheck-suppress knownConditionTrueFalse ; set by the reader
      if (format) {
        if (format->pb) avio_closep(&format->pb);
        avformat_free_context(format);
      }
    }
  } out;
  check(avformat_alloc_output_context2(&out.format, nullptr, "mp4",
                                       file.temp_path().c_str()),
        "opening the MP4 muxer");
  out.format->flags |= AVFMT_FLAG_BITEXACT;
  AVStream* os = avformat_new_stream(out.format, nullptr);
  if (!os || !out.packet) throw RenderError(what + ": out of memory");
  const AVRational rate = av_d2q(fps, 100000);
  const AVRational frame_time = av_inv_q(rate);
  int64_t frames_before = 0;  // frames of the parts already copied
  for (size_t i = 0; i < parts.size(); ++i) {
    Input in;
    check(avformat_open_input(&in.format, parts[i].c_str(), nullptr, nullptr),
          "opening " + parts[i]);
    if (in.format->nb_streams != 1 ||
        in.format->streams[0]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) {
      throw RenderError(what + ": " + parts[i] + " is not one video stream");
    }
    const AVStream* is = in.format->streams[0];
    if (i == 0) {
      check(avcodec_parameters_copy(os->codecpar, is->codecpar),
            "copying the stream parameters");
      os->codecpar->codec_tag = 0;
      os->time_base = is->time_base;
      os->avg_frame_rate = rate;
      check(
          avio_open(&out.format->pb, file.temp_path().c_str(), AVIO_FLAG_WRITE),
          "opening the file");
      check(avformat_write_header(out.format, nullptr),
            "writing the MP4 header");
    } else if (!SameExtradata(os->codecpar, is->codecpar)) {
      throw RenderError(what + ": " + parts[i] + " was encoded with other " +
                        "settings than " + parts[0]);
    }
    const int64_t offset =
        av_rescale_q(frames_before, frame_time, is->time_base);
    AVPacket* p = out.packet;
    while (av_read_frame(in.format, p) >= 0) {
      if (p->pts != AV_NOPTS_VALUE) p->pts += offset;
      if (p->dts != AV_NOPTS_VALUE) p->dts += offset;
      av_packet_rescale_ts(p, is->time_base, os->time_base);
      p->stream_index = os->index;
      p->pos = -1;
      ++frames_before;
      check(av_write_frame(out.format, p), "writing");
      av_packet_unref(p);
    }
  }
  check(av_write_trailer(out.format), "writing the MP4 index");
  check(avio_closep(&out.format->pb), "closing the file");
  file.Commit();
}

VideoInfo ReadVideoInfo(const std::string& path) {
  AVFormatContext* format = nullptr;
  int r = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (r < 0)
    throw RenderError(path + ": cannot open video (" + AvError(r) + ")");
  struct Closer {
    AVFormatContext** f = nullptr;
    AVCodecContext* c = nullptr;
    AVPacket* p = nullptr;
    AVFrame* fr = nullptr;
    ~Closer() {
      // cppcheck-suppress knownConditionTrueFalse ; set after construction
      if (fr) av_frame_free(&fr);
      // cppcheck-suppress knownConditionTrueFalse ; set after construction
      if (p) av_packet_free(&p);
      if (c) avcodec_free_context(&c);
      avformat_close_input(f);
    }
  } closer{&format};
  r = avformat_find_stream_info(format, nullptr);
  if (r < 0) throw RenderError(path + ": no stream info (" + AvError(r) + ")");
  const AVCodec* decoder = nullptr;
  const int index =
      av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || !decoder) throw RenderError(path + ": no video stream");
  AVStream* stream = format->streams[index];
  VideoInfo info;
  info.width = stream->codecpar->width;
  info.height = stream->codecpar->height;
  info.fps = av_q2d(stream->avg_frame_rate);
  info.codec = avcodec_get_name(stream->codecpar->codec_id);
  if (format->duration > 0) {
    info.duration = static_cast<double>(format->duration) / AV_TIME_BASE;
  }
  closer.c = avcodec_alloc_context3(decoder);
  closer.p = av_packet_alloc();
  closer.fr = av_frame_alloc();
  avcodec_parameters_to_context(closer.c, stream->codecpar);
  r = avcodec_open2(closer.c, decoder, nullptr);
  if (r < 0)
    throw RenderError(path + ": cannot open decoder (" + AvError(r) + ")");
  auto drain = [&] {
    while (avcodec_receive_frame(closer.c, closer.fr) >= 0) {
      const double t =
          closer.fr->best_effort_timestamp * av_q2d(stream->time_base);
      if (info.frames++ == 0) info.first_time = t;
      info.last_time = t;
    }
  };
  while (av_read_frame(format, closer.p) >= 0) {
    if (closer.p->stream_index == index) {
      avcodec_send_packet(closer.c, closer.p);
      drain();
    }
    av_packet_unref(closer.p);
  }
  avcodec_send_packet(closer.c, nullptr);
  drain();
  return info;
}

}  // namespace finwing::render
