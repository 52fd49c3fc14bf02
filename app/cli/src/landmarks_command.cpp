// rosto landmarks: the 68 face landmarks of photos, for checking a photo session and for other
// tools.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rosto/core/error.hpp"
#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::cli {

void addLandmarksCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::vector<std::string> photos;
        std::string model;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "landmarks", "print the 68 face landmarks of photos (dlib), one row per point");
    command->footer(
        "Output: file<TAB>point<TAB>x<TAB>y, points 1-68 as in the iBUG 300-W scheme (1-17 jaw, "
        "18-27 brows, 28-36 nose, 37-48 eyes, 49-68 lips), pixels of the upright photo (EXIF "
        "orientation applied). A photo with several faces gives the largest; a face turned or "
        "tilted by more than 10° is named on standard error; a photo without a face is named "
        "there too and the exit status is 2.");
    command->add_option("PHOTO", o->photos, "JPEG or PNG photos")->required();
    command->add_option("--model", o->model, "a dlib 68-point shape predictor")->type_name("FILE");
    command->callback([o, &io] {
        const photo_builder::LandmarkDetector detector(
            o->model.empty() ? photo_builder::kDefaultModel : std::filesystem::path(o->model));
        io.out << "file\tpoint\tx\ty\n";
        int withoutFace = 0;
        for (const auto& file : o->photos) {
            const ui::Photo photo = ui::loadPhoto(file);
            const auto faces = detector.detect(photo.image);
            if (faces.empty()) {
                io.err << "rosto: " << file << ": no face found\n";
                ++withoutFace;
                continue;
            }
            if (faces.size() > 1) {
                io.err << "rosto: " << file << ": " << faces.size()
                       << " faces; the largest is given\n";
            }
            if (const photo_builder::FacePose pose = photo_builder::estimatePose(faces[0]);
                !pose.frontal()) {
                char angles[96];
                std::snprintf(angles, sizeof angles, "yaw %.0f°, roll %.0f°", pose.yawDegrees,
                              pose.rollDegrees);
                io.err << "rosto: " << file << ": the face is not frontal (" << angles << ")\n";
            }
            for (int i = 0; i < photo_builder::kLandmarks; ++i) {
                const synth::Point2 p = faces[0].points[static_cast<size_t>(i)];
                io.out << file << '\t' << i + 1 << '\t' << p.x << '\t' << p.y << '\n';
            }
        }
        if (withoutFace > 0) {
            throw core::InputError("landmarks: " + std::to_string(withoutFace) + " of " +
                                   std::to_string(o->photos.size()) + " photos have no face");
        }
    });
}

}  // namespace rosto::cli
