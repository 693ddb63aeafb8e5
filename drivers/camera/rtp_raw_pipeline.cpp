#include "drivers/camera/rtp_raw_pipeline.hpp"

namespace uvms::drivers {

std::string rtpRawReceivePipeline(const RtpRawSource& source, cv::Size image_size) {
  return "udpsrc address=" + source.address + " port=" + std::to_string(source.port) +
         " buffer-size=8000000 caps=\"application/x-rtp,media=(string)video,"
         "clock-rate=(int)90000,encoding-name=(string)RAW,sampling=(string)BGR,"
         "depth=(string)8,width=(string)" +
         std::to_string(image_size.width) + ",height=(string)" + std::to_string(image_size.height) +
         "\" ! rtpvrawdepay ! appsink max-buffers=1 drop=true sync=false";
}

std::string rtpRawSendPipeline(const std::string& host, int port) {
  return "appsrc ! videoconvert ! video/x-raw,format=BGR ! rtpvrawpay mtu=60000 ! udpsink host=" +
         host + " port=" + std::to_string(port) + " sync=false";
}

}  // namespace uvms::drivers
