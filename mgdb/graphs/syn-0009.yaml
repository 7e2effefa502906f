id: syn-0009
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: LEG_B, length: 0.23353279081593556, volume: 0.24083519285941982,
  height: 0.44661883018047405}
- {id: 1, label: ARM_B, length: 0.1784281305469026, volume: 0.09818297736691106, height: 0.8232020547945206}
- {id: 2, label: BODY, length: 0.07786454293285992, volume: 0.19126554032515142, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.07779469209615927, volume: 0.11109340133885878, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.25772473988020383, volume: 0.263787057698438, height: 0.26900933095096274}
- {id: 5, label: ARM_A, length: 0.17465510372793894, volume: 0.09483583041122093,
  height: 0.8232020547945206}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
