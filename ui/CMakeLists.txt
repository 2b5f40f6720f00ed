# Qt6 widgets and VTK views of OpenFab Studio.
