#pragma once
// Translates Qt input events into the events a VTK interactor style reacts
// to (camera rotate/pan/zoom, image pan/zoom, key bindings). VTK counts
// pixels in device pixels from the bottom-left, Qt in logical pixels from
// the top-left.
class QEvent;
class vtkRenderWindowInteractor;

namespace openfab::ui {

// Non-input events are ignored. Qt still handles every event afterwards, so
// widgets can add their own reactions (hover readouts, shortcuts).
void forwardToInteractor(QEvent& event, vtkRenderWindowInteractor& interactor,
                         double devicePixelRatio);

}  // namespace openfab::ui
