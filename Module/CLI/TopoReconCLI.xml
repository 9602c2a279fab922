<?xml version="1.0" encoding="utf-8"?>
<executable>
  <category>Surface Models</category>
  <title>TopoRecon Reconstruction</title>
  <description><![CDATA[Reconstructs one closed surface of a prescribed genus that interpolates closed curves drawn on arbitrarily oriented slices (Zou, Holloway, Carr and Ju, SIGGRAPH 2015), optionally guided by the scalar volume the curves were drawn on. Each closed-curve markups node is one curve; its control points must lie in one plane. The output model has exactly the requested genus, or the module fails with a message that lists the genera the curves can reach.]]></description>
  <version>0.1.0</version>
  <documentation-url>https://github.com/toporecon/toporecon#in-3d-slicer</documentation-url>
  <license>BSD</license>
  <contributor>TopoRecon developers</contributor>
  <acknowledgements><![CDATA[Method: M. Zou, M. Holloway, N. Carr, T. Ju, Topology-constrained surface reconstruction from cross-sections, ACM TOG 34(4), 2015.]]></acknowledgements>
  <parameters>
    <label>Inputs</label>
    <description><![CDATA[Curves and the volume]]></description>
    <pointfile fileExtensions=".mrk.json" type="any" multiple="true">
      <name>curves</name>
      <longflag>curves</longflag>
      <label>Closed curves</label>
      <channel>input</channel>
      <description><![CDATA[Closed-curve markups files (one curve or several per file, each curve on any plane). Read in the coordinate system each file states (Slicer writes LPS). Slicer's generic CLI panel offers one node here; pass several curves from Python (slicer.cli.run) or the command line (--curves a.mrk.json --curves b.mrk.json ...).]]></description>
    </pointfile>
    <image type="scalar">
      <name>inputVolume</name>
      <longflag>inputVolume</longflag>
      <label>Intensity volume</label>
      <channel>input</channel>
      <description><![CDATA[Optional scan the curves were drawn on: its intensities bias the random walk (paper Eq. 2), so that sparse curves still give the right shape.]]></description>
    </image>
  </parameters>
  <parameters>
    <label>Reconstruction</label>
    <description><![CDATA[Topology and weights]]></description>
    <integer>
      <name>genus</name>
      <longflag>genus</longflag>
      <label>Genus</label>
      <description><![CDATA[Number of handles of the surface: 0 for most organs, 1 or more for a vertebra.]]></description>
      <default>0</default>
      <constraints><minimum>0</minimum><maximum>20</maximum><step>1</step></constraints>
    </integer>
    <double>
      <name>beta</name>
      <longflag>beta</longflag>
      <label>Beta</label>
      <description><![CDATA[Fall-off of the random walk's weights with the intensity difference (paper Eq. 2); only used with an intensity volume.]]></description>
      <default>100</default>
      <constraints><minimum>0</minimum><maximum>10000</maximum><step>10</step></constraints>
    </double>
  </parameters>
  <parameters advanced="true">
    <label>Advanced</label>
    <description><![CDATA[Resolution, smoothing, search and the shape prior]]></description>
    <double>
      <name>meshDensity</name>
      <longflag>meshDensity</longflag>
      <label>Mesh density</label>
      <description><![CDATA[Edge length of the face triangulation relative to the curves' bounding-box diagonal; smaller is finer and slower.]]></description>
      <default>0.04</default>
      <constraints><minimum>0.005</minimum><maximum>0.2</maximum><step>0.005</step></constraints>
    </double>
    <integer>
      <name>smoothing</name>
      <longflag>smoothing</longflag>
      <label>Smoothing iterations</label>
      <description><![CDATA[Refinement and surface-diffusion fairing iterations; 0 keeps the raw tiles.]]></description>
      <default>3</default>
      <constraints><minimum>0</minimum><maximum>20</maximum><step>1</step></constraints>
    </integer>
    <integer>
      <name>beam</name>
      <longflag>beam</longflag>
      <label>Beam width</label>
      <description><![CDATA[Keep this many best states per step of the topology search; 0 is the exact search.]]></description>
      <default>0</default>
      <constraints><minimum>0</minimum><maximum>10000</maximum><step>1</step></constraints>
    </integer>
    <double>
      <name>priorBeta</name>
      <longflag>priorBeta</longflag>
      <label>Shape prior beta</label>
      <description><![CDATA[Without an intensity volume, the random walk is weighted by one smooth implicit surface through all the curves, so that a part cut by no plane follows its neighbours; this is its Eq. 2 beta. 0 gives uniform weights, as the paper.]]></description>
      <default>100</default>
      <constraints><minimum>0</minimum><maximum>10000</maximum><step>10</step></constraints>
    </double>
    <double>
      <name>curveSmoothing</name>
      <longflag>curveSmoothing</longflag>
      <label>Curve smoothing (mm)</label>
      <description><![CDATA[Smooth each curve in its plane by a Gaussian of this width along it (in mm) before reconstructing: for jittered or staircase curves, whose zigzag the surface would otherwise follow. The surface then passes through the smoothed curves. 0 keeps the curves as drawn.]]></description>
      <default>0</default>
      <constraints><minimum>0</minimum><maximum>100</maximum><step>0.5</step></constraints>
    </double>
  </parameters>
  <parameters>
    <label>Outputs</label>
    <description><![CDATA[The surface and the report]]></description>
    <geometry type="model" fileExtensions=".vtk">
      <name>outputModel</name>
      <longflag>outputModel</longflag>
      <label>Output model</label>
      <channel>output</channel>
      <description><![CDATA[The reconstructed closed surface. Written only on success.]]></description>
    </geometry>
    <file fileExtensions=".json">
      <name>outputReport</name>
      <longflag>outputReport</longflag>
      <label>Report</label>
      <channel>output</channel>
      <description><![CDATA[Optional JSON report: achieved genus and score, the best score of every genus the curves can reach (genusScores), stage times, checks, surface quality and every repair made to the curves.]]></description>
    </file>
  </parameters>
</executable>
