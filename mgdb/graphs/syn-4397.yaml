id: syn-4397
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1800
nodes:
- {id: 0, label: LEG_B, length: 0.2681065649792305, volume: 0.24243228890069038, height: 0.27536231884057955}
- {id: 1, label: LOWBODY, length: 0.07293590305202617, volume: 0.16171003717472118,
  height: 0.6533333333333333}
- {id: 2, label: LEG_A, length: 0.2701829538970594, volume: 0.2450876261285183, height: 0.2638888888888889}
- {id: 3, label: ARM_B, length: 0.1590581222849383, volume: 0.08616569304301645, height: 0.8046222222222221}
- {id: 4, label: BODY, length: 0.032438348316004666, volume: 0.04845990440785979,
  height: 0.7681481481481481}
- {id: 5, label: HEAD_UPARM, length: 0.08356508025439086, volume: 0.14750398300584175,
  height: 0.9063703703703703}
- {id: 6, label: ARM_A, length: 0.11371302721635014, volume: 0.0686404673393521, height: 0.7081481481481481}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
