id: syn-0043
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1535737486601708, volume: 0.09822689471206654, height: 0.6819620253164556}
- {id: 1, label: BODY, length: 0.08501689892158155, volume: 0.20100423662325437, height: 0.6020569620253163}
- {id: 2, label: HEAD, length: 0.07888280694323777, volume: 0.11689941942570217, height: 0.8028933092224233}
- {id: 3, label: LEG_B, length: 0.2533761754762117, volume: 0.24541032480778283, height: 0.230661040787623}
- {id: 4, label: ARM_A, length: 0.17457520456231776, volume: 0.09854071865683352,
  height: 0.8363471971066907}
- {id: 5, label: LEG_A, length: 0.25457516543648046, volume: 0.23991840577436058,
  height: 0.24256697085663814}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
