#include "stack_quantity_layer.h"

#include "io/pressure_map_image.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <QImage>

namespace waymark {

vtkSmartPointer<vtkActor> makeQuantityLayerActor(const QuantityGrid& grid) {
    // The editor's image has its top row first; VTK's texture wants row 0 at the bottom, as the grid has.
    const QImage cells = renderQuantityLayer(grid, 1.0).convertToFormat(QImage::Format_RGBA8888);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(grid.width, grid.height, 1);
    auto rgba = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(vtkIdType(grid.width) * grid.height);
    for (int row = 0; row < grid.height; ++row)
        std::copy_n(cells.constScanLine(grid.height - 1 - row), std::size_t(grid.width) * 4,
                    rgba->GetPointer(vtkIdType(row) * grid.width * 4));
    image->GetPointData()->SetScalars(rgba);

    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    const double x0 = grid.originX, y0 = grid.originY;
    plane->SetOrigin(x0, y0, 0);
    plane->SetPoint1(x0 + grid.width * grid.cellM, y0, 0);
    plane->SetPoint2(x0, y0 + grid.height * grid.cellM, 0);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(plane->GetOutputPort());
    auto texture = vtkSmartPointer<vtkTexture>::New();
    texture->SetInputData(image);
    texture->InterpolateOff(); // cells, as in the editor
    texture->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetTexture(texture);
    actor->PickableOff();
    actor->GetProperty()->LightingOff();
    // Opaque, in the opaque pass: empty cells are alpha 0, which VTK's fragment shader discards, so the
    // map shows there. (Blending a translucent layer through the floors' planes would need depth
    // peeling, which washes the colours out on software OpenGL.)
    actor->SetForceOpaque(true);
    return actor;
}

vtkSmartPointer<vtkScalarBarActor> makeQuantityLegend(const QuantityGrid& grid, MapQuantity quantity) {
    auto table = vtkSmartPointer<vtkLookupTable>::New();
    constexpr int kColours = 256;
    table->SetNumberOfTableValues(kColours);
    for (int i = 0; i < kColours; ++i) {
        const QRgb c = viridis(double(i) / (kColours - 1));
        table->SetTableValue(i, qRed(c) / 255.0, qGreen(c) / 255.0, qBlue(c) / 255.0, 1.0);
    }
    table->SetRange(grid.min, grid.max > grid.min ? grid.max : grid.min + 1e-3);
    table->Build();
    auto legend = vtkSmartPointer<vtkScalarBarActor>::New();
    legend->SetLookupTable(table);
    legend->SetTitle(quantity == MapQuantity::Pressure ? "hPa"
                                                       : "\xC2\xB0"
                                                         "C");
    legend->SetLabelFormat(quantity == MapQuantity::Pressure ? "%.3f" : "%.2f");
    legend->SetNumberOfLabels(5);
    legend->SetMaximumWidthInPixels(90);
    legend->SetMaximumHeightInPixels(260);
    legend->GetPositionCoordinate()->SetValue(0.90, 0.06);
    legend->SetWidth(0.09);
    legend->SetHeight(0.4);
    legend->UnconstrainedFontSizeOn(); // the sizes below, not scaled with the bar
    for (vtkTextProperty* t : {legend->GetTitleTextProperty(), legend->GetLabelTextProperty()}) {
        t->SetColor(0.12, 0.14, 0.18); // the stack's background is light
        t->SetFontSize(14);
        t->ItalicOff();
        t->ShadowOff();
    }
    return legend;
}

} // namespace waymark
