id: syn-3755
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_B, length: 0.19560311762079355, volume: 0.11014008482200233,
  height: 0.17562724014336917}
- {id: 1, label: BODY_LEGS, length: 0.20936195254888473, volume: 0.45032772137257426,
  height: 0.5930555555555556}
- {id: 2, label: ARM_B, length: 0.147487518508196, volume: 0.11450970312299191, height: 0.7646376811594203}
- {id: 3, label: LEG_A, length: 0.20920613157530002, volume: 0.11322452126975968,
  height: 0.16417508417508414}
- {id: 4, label: BODY, length: 0.02585519634851018, volume: 0.01979180053977638, height: 0.82}
- {id: 5, label: HEAD, length: 0.0850429384604796, volume: 0.12196375787173887, height: 0.92}
- {id: 6, label: ARM_A, length: 0.12744314493783598, volume: 0.07004241100115667,
  height: 0.7631746031746033}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
