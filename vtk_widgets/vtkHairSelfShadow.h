#pragma once
/**
 * @class vtkHairSelfShadow
 * @brief The hair's shadow on itself from one directional light, shared by the strand actors
 * that draw one groom (hair::OpacityShadow over all of their strands).
 *
 * Casters are the algorithms whose polyline outputs are the strands (vtkHairStrandSource, or a
 * trivial producer of a vtkPolyData): Update() brings them up to date and rebuilds the shadow
 * when their points, lines or "Width" arrays, the light or the fibre width changed; each actor
 * then reads its own points' transmittance with Transmittances(). Widths come from a caster's
 * "Width" point array where it has one (nodes of width 0 there take the default width).
 *
 * While Frozen (a view sets it while the user paints) Update() touches neither the casters nor
 * the shadow, and transmittances come from the last shadow built: what is too slow for every
 * stamp is done once for the still frame.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkObject.h>
#include <vtkSmartPointer.h> // for the casters

#include <memory>
#include <vector>

class vtkAlgorithm;
class vtkFloatArray;
class vtkPolyData;

namespace hair
{
class OpacityShadow;
}

class VTKHAIRWIDGETS_EXPORT vtkHairSelfShadow : public vtkObject
{
public:
  static vtkHairSelfShadow* New();
  // clang-format off
  vtkTypeMacro(vtkHairSelfShadow, vtkObject)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The strands that cast the shadow.
  void AddCaster(vtkAlgorithm* producer);
  void RemoveAllCasters();
  int GetNumberOfCasters() const { return static_cast<int>(this->Casters.size()); }
  ///@}

  ///@{
  /// The grid: cells across the light (default 160) and along it (128); the share of a fibre's
  /// area that stops light (default 1).
  vtkSetClampMacro(Columns, int, 4, 1024);
  vtkGetMacro(Columns, int);
  vtkSetClampMacro(Slices, int, 4, 1024);
  vtkGetMacro(Slices, int);
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  ///@}

  ///@{
  /// Keep the last shadow (see the class description).
  vtkSetMacro(Frozen, bool);
  vtkGetMacro(Frozen, bool);
  ///@}

  /**
   * The shadow of the casters for a light towards @p towardsLight (world coordinates) and fibres
   * @p width wide (world units) where they carry no widths. Returns whether it was rebuilt.
   */
  bool Update(const double towardsLight[3], double width);

  /// The bounds of every caster's strands (brought up to date first; uninitialised when none):
  /// where actors sharing this shadow measure a width in pixels, so that they agree on it.
  void GetCasterBounds(double bounds[6]);

  /// The key light's transmittance at every point of @p strands into @p out (resized to the
  /// point count; 1 everywhere before the first Update()).
  void Transmittances(vtkPolyData* strands, vtkFloatArray* out) const;

  /**
   * The hair's shadow on a surface under it: @p skin's points given vertex colours (the point
   * scalars "SkinUnderHair") of @p colour darkened by the share @p keyShare of its light that the
   * key light brings and the hair in front takes away, colour × (1 − keyShare (1 − T)).
   */
  void ShadeSkin(vtkPolyData* skin, const double colour[3], double keyShare) const;
  /// The key light's share of the skin's light that renderers give ShadeSkin() (the skin is also
  /// lit by VTK's headlight).
  static constexpr double SkinKeyShare = 0.5;

  /// How many times the shadow was rebuilt: a caller's cue that transmittances changed.
  int GetBuilds() const { return this->Builds; }

protected:
  vtkHairSelfShadow();
  ~vtkHairSelfShadow() override;

private:
  vtkHairSelfShadow(const vtkHairSelfShadow&) = delete;
  void operator=(const vtkHairSelfShadow&) = delete;

  std::vector<vtkSmartPointer<vtkAlgorithm>> Casters;
  int Columns = 160;
  int Slices = 128;
  double Opacity = 1.0;
  bool Frozen = false;
  int Builds = 0;
  std::unique_ptr<hair::OpacityShadow> Shadow;
  // What the shadow was built from: each caster's output, points, lines and widths times.
  std::vector<unsigned long long> BuiltFrom;
  double BuiltLight[3] = { 0.0, 0.0, 0.0 };
  double BuiltWidth = -1.0;
  vtkMTimeType BuiltSettings = 0;
};
