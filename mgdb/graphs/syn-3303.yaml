id: syn-3303
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17138577141313166, volume: 0.1009840098400984, height: 0.8395061728395061}
- {id: 1, label: LEG_B, length: 0.200598167659996, volume: 0.22460024600246, height: 0.46884185773074666}
- {id: 2, label: BODY, length: 0.07073333211129051, volume: 0.1546740467404674, height: 0.6859567901234569}
- {id: 3, label: HEAD, length: 0.12993875471263325, volume: 0.14920049200492003, height: 0.9241622574955909}
- {id: 4, label: LEG_A, length: 0.2431116780505262, volume: 0.2736777367773678, height: 0.27920227920227914}
- {id: 5, label: ARM_A, length: 0.18423229605242245, volume: 0.09686346863468634,
  height: 0.8377425044091712}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
