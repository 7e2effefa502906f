id: syn-4673
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.1011034592258727, volume: 0.1977669123549588,
  height: 0.9142857142857144}
- {id: 1, label: BODY_ARM, length: 0.108737489590352, volume: 0.20389695687075823,
  height: 0.7250588697017268}
- {id: 2, label: ARM_A, length: 0.19065162634376878, volume: 0.10245931547836241,
  height: 0.6204761904761904}
- {id: 3, label: LEG_A, length: 0.25620485019683437, volume: 0.19783988907538494,
  height: 0.2536855531686359}
- {id: 4, label: LEG_B, length: 0.3433025746431721, volume: 0.2980369262205357, height: 0.3131102440976391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
