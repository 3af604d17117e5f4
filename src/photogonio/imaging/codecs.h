#pragma once
// OpenCV's image codecs, loaded on first use from the codec plugin (imaging/codec_table.h).
// The flags and parameters are OpenCV's (cv::IMREAD_*, cv::IMWRITE_*).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace photogonio::imaging::codecs {

cv::Mat read(const std::string& path, int flags);
cv::Mat decode(const std::vector<unsigned char>& bytes, int flags);
bool encode(const std::string& extension, const cv::Mat& image, std::vector<unsigned char>& out,
            const std::vector<int>& params = {});
bool have_writer(const std::string& extension);

}  // namespace photogonio::imaging::codecs
