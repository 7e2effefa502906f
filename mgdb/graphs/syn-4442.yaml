id: syn-4442
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2880
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2880
nodes:
- {id: 0, label: LEG_B, length: 0.20866004010704678, volume: 0.14522875816993464,
  height: 0.19982633235645283}
- {id: 1, label: BODY_LEGS, length: 0.14072911250877385, volume: 0.3826143790849673,
  height: 0.5786107392533095}
- {id: 2, label: LEG_A, length: 0.20738118284489512, volume: 0.15568627450980393,
  height: 0.19452167644938728}
- {id: 3, label: ARM_B, length: 0.20762039529616366, volume: 0.10705882352941176,
  height: 0.8712349397590362}
- {id: 4, label: HEAD, length: 0.08481621542507647, volume: 0.12209150326797386, height: 0.848644578313253}
- {id: 5, label: ARM_A, length: 0.15079305381804414, volume: 0.0873202614379085, height: 0.7545180722891568}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
