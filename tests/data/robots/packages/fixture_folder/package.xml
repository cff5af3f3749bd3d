<?xml version="1.0"?>
<!-- The folder is fixture_folder; the package is fixture_meshes (found by reading this file). -->
<package format="2">
  <name>fixture_meshes</name>
  <version>0.0.1</version>
  <description>Test meshes for the URDF loader.</description>
</package>
