id: syn-0928
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2352636272555947, volume: 0.5173141149586922,
  height: 0.5136986301369864}
- {id: 1, label: ARM_B, length: 0.19577188027552234, volume: 0.12111091580242575,
  height: 0.842791911285062}
- {id: 2, label: BODY, length: 0.02520491262882033, volume: 0.02698189488486553, height: 0.7865296803652967}
- {id: 3, label: LEG_B, length: 0.1337326376797227, volume: 0.06846545965899105, height: 0.126766688410524}
- {id: 4, label: LEG_A, length: 0.14608428351864183, volume: 0.06556512568113905,
  height: 0.11975923619759234}
- {id: 5, label: HEAD, length: 0.08695333965477177, volume: 0.12875725083494463, height: 0.904109589041096}
- {id: 6, label: ARM_A, length: 0.17698931898692633, volume: 0.07180523817894183,
  height: 0.778932451582428}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
