id: syn-3769
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_B, length: 0.2990144001163294, volume: 0.25201175118150465, height: 0.2851370851370852}
- {id: 1, label: BODY_ARM, length: 0.13001660827612244, volume: 0.2858602631242815,
  height: 0.6753246753246753}
- {id: 2, label: LEG_A, length: 0.3051866966930722, volume: 0.23221356495082382, height: 0.2851370851370852}
- {id: 3, label: HEAD_UPARM, length: 0.11240135594437552, volume: 0.1500830246519351,
  height: 0.8961038961038961}
- {id: 4, label: ARM_A, length: 0.15338093897010052, volume: 0.07983139609145484,
  height: 0.7036599763872489}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
