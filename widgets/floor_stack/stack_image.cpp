#include "stack_image.h"

#include <QPainter>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <X11/Xlib.h>

#include <cstdlib>

namespace waymark {

bool xDisplayAvailable() {
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
        return false;
    Display* display = XOpenDisplay(name);
    if (!display)
        return false;
    XCloseDisplay(display);
    return true;
}

Result<QImage> renderFloorStackImage(const Project& project, const StackImageOptions& options) {
    if (!xDisplayAvailable())
        return Error{
            {}, {}, QStringLiteral("no X display to render with (DISPLAY is unset or does not answer)"), {}};
    if (options.size.width() < 16 || options.size.height() < 16 || options.size.width() > 8192 ||
        options.size.height() > 8192)
        return Error{{}, {}, QStringLiteral("image size must be between 16 and 8192 pixels a side"), {}};

    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(0.97, 0.97, 0.98);
    renderer->SetBackground2(0.80, 0.85, 0.91);
    renderer->GradientBackgroundOn();
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetAlphaBitPlanes(1);
    window->SetSize(options.size.width(), options.size.height());
    window->AddRenderer(renderer);

    QImage image;
    {
        FloorStackScene scene(renderer);
        scene.setOptions(project, options.scene);
        if (!options.route.empty())
            scene.setRoute(project, options.route);
        scene.applyCamera(options.camera);
        window->Render();

        auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
        grab->SetInput(window);
        grab->SetInputBufferTypeToRGB();
        grab->ReadFrontBufferOff();
        grab->Update();
        vtkImageData* data = grab->GetOutput();
        int dims[3];
        data->GetDimensions(dims);
        auto* pixels = static_cast<unsigned char*>(data->GetScalarPointer());
        image = QImage(dims[0], dims[1], QImage::Format_RGB888);
        for (int y = 0; y < dims[1]; ++y) // VTK's rows start at the bottom
            std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + std::size_t(y) * dims[0] * 3,
                        std::size_t(dims[0]) * 3);
    }
    window->Finalize();
    image = image.convertToFormat(QImage::Format_ARGB32);

    if (options.caption) {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        QFont font = painter.font();
        font.setPixelSize(std::max(12, options.size.height() / 50));
        painter.setFont(font);
        const QString title = project.name.isEmpty() ? QStringLiteral("Floor stack") : project.name;
        const QString info = QStringLiteral("%1 floor(s) · camera %2 · vertical scale ×%3")
                                 .arg(project.floors.size())
                                 .arg(toString(options.camera))
                                 .arg(options.scene.exaggeration, 0, 'g', 3);
        const int line = QFontMetrics(font).height();
        painter.fillRect(QRect(0, 0, image.width(), line * 2 + 16), QColor(255, 255, 255, 200));
        painter.setPen(Qt::black);
        painter.drawText(QPoint(12, 8 + QFontMetrics(font).ascent()), title);
        painter.setPen(QColor(70, 70, 70));
        painter.drawText(QPoint(12, 8 + line + QFontMetrics(font).ascent()), info);
    }
    return image;
}

} // namespace waymark
