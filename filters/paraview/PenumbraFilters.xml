<!--
  ParaView server-manager description of the Penumbra pipeline filters
  (Penumbra::Filters). Not built yet: see README.md in this folder.
  Every property maps onto an existing Set* method; the C++ stays plain VTK.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PenumbraSceneSource" class="vtkPenumbraSceneSource" label="Penumbra Scene">
      <Documentation short_help="Reads a Penumbra scene file and produces one of its frames.">
        Scene polygons (PolygonId, ObjectId, Dynamic) on output 0, lights (LightId, Radiance)
        on output 1. The file is read once; a Frame change only moves the dynamic objects.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The scene file (*.scene.json).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Frame" command="SetFrame" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The frame to produce (dynamic objects at their pose of that frame).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Polygons" index="0"/>
      <OutputPort name="Lights" index="1"/>
      <Hints>
        <ReaderFactory extensions="scene.json" file_description="Penumbra scene files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="PenumbraSurfaceIndex" class="vtkPenumbraSurfaceIndex" label="Penumbra Surface Index">
      <Documentation short_help="Builds or updates the grid and discontinuity surfaces.">
        Holds the shadow solution; a frame change of the same scene takes the incremental update.
        Output 0: the surfaces' visible pieces (EventType, LightId, generator ids); output 1: the
        voxel grid (PolygonCount, SurfaceCount).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="GridResolution" command="SetGridResolution" number_of_elements="3"
                         default_values="15 15 15">
        <IntRangeDomain name="range" min="1 1 1"/>
        <Documentation>Voxels per axis of the regular grid (a change rebuilds from scratch).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surfaces" index="0"/>
      <OutputPort name="Grid" index="1"/>
    </SourceProxy>

    <SourceProxy name="PenumbraMeshUpdate" class="vtkPenumbraMeshUpdate" label="Penumbra Mesh Update">
      <Documentation short_help="The discontinuity mesh of the frame, updated incrementally.">
        Output 0: triangulated mesh (PolygonId, FaceId, Irradiance at the corners); output 1: edges
        (EventType, LightId); output 2: the modified regions R2d of the last update.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="LastUpdateIncremental" command="GetLastUpdateIncremental"
                         information_only="1">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <DoubleVectorProperty name="LastUpdateSeconds" command="GetLastUpdateSeconds"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Edges" index="1"/>
      <OutputPort name="ModifiedRegions" index="2"/>
    </SourceProxy>

    <SourceProxy name="PenumbraMotionVolume" class="vtkPenumbraMotionVolume" label="Penumbra Motion Volume">
      <Documentation short_help="The motion volumes of the last update (LightId, Part)."/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
      </InputProperty>
    </SourceProxy>

    <SourceProxy name="PenumbraBackprojectionIrradiance" class="vtkPenumbraBackprojectionIrradiance"
                 label="Penumbra Backprojection Irradiance">
      <Documentation short_help="Exact irradiance on the refined mesh.">
        Point data Irradiance (W/m2), and Illuminance (lux) when the lights are luminances.
        Changing the tolerance does not recompute the mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="RefinementTolerance" command="SetRefinementTolerance"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Interpolation error allowed, relative to the frame's maximum (0: no refinement).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LightsInLuminance" command="SetLightsInLuminance"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>The scene's light values are luminances (cd/m2): add Illuminance (lux).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
