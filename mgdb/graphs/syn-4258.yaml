id: syn-4258
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.16232083678834522, volume: 0.1103081019399011, height: 0.6830238726790451}
- {id: 1, label: BODY_LEGS, length: 0.14819994098628803, volume: 0.396221630531254,
  height: 0.6086456278763971}
- {id: 2, label: BODY, length: 0.024160310917802692, volume: 0.01622923798656016,
  height: 0.7905982905982906}
- {id: 3, label: HEAD, length: 0.08639103253400551, volume: 0.11373145682769113, height: 0.9099715099715099}
- {id: 4, label: ARM_A, length: 0.15510413269925008, volume: 0.08368200836820083,
  height: 0.7439458689458689}
- {id: 5, label: LEG_B, length: 0.19854000225093743, volume: 0.14378090528718143,
  height: 0.22210012210012212}
- {id: 6, label: LEG_A, length: 0.225283743823371, volume: 0.13604665905921134, height: 0.21842355175688508}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
