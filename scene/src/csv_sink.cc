// The per-frame report as CSV.
#include "file_sink.h"

namespace reach {
namespace {

class CsvSink : public sink::FileSink {
 public:
  using FileSink::FileSink;
  std::vector<std::string> Finish(const SceneRecording& rec) override {
    Labelled([&] { SaveReportCsv(rec.report, target_.path, rec.names); });
    return {Shown(target_.path)};
  }
};

}  // namespace

std::unique_ptr<RecordingSink> MakeCsvSink(const SinkTarget& target) { return std::make_unique<CsvSink>(target); }

extern const FileFormat kCsvFormat = {
    "csv", ".csv", false, [](const SinkTarget& target, const SinkInputs&) { return MakeCsvSink(target); }, nullptr,
    nullptr};

}  // namespace reach
