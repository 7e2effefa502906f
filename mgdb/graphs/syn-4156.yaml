id: syn-4156
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_A, length: 0.1996964685282802, volume: 0.09160696008188332, height: 0.8425665101721438}
- {id: 1, label: HEAD, length: 0.058653868805916935, volume: 0.1027379733879222, height: 0.7381324986958789}
- {id: 2, label: BODY, length: 0.08587139716992098, volume: 0.18743602865916068, height: 0.5919104369808595}
- {id: 3, label: ARM_B, length: 0.17933879157572166, volume: 0.09723643807574206,
  height: 0.6606304493628437}
- {id: 4, label: LEG_A, length: 0.2529662570935529, volume: 0.2755885363357216, height: 0.5920827998292788}
- {id: 5, label: LEG_B, length: 0.22347321682660742, volume: 0.24539406345957007,
  height: 0.24007105697246545}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
