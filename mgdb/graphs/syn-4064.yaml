id: syn-4064
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2370
nodes:
- {id: 0, label: ARM_A, length: 0.11499464522750026, volume: 0.11161104861892264,
  height: 0.6266666666666666}
- {id: 1, label: LEG_B, length: 0.29115630671135423, volume: 0.2215973003374578, height: 0.26227272727272727}
- {id: 2, label: BODY, length: 0.08678305334925973, volume: 0.11561054868141482, height: 0.6461904761904761}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11621281583862401, volume: 0.2432195975503062,
  height: 0.8666666666666667}
- {id: 4, label: LEG_A, length: 0.27049555040037054, volume: 0.2230971128608924, height: 0.25525925925925924}
- {id: 5, label: LOWARM_A, length: 0.12035762847289135, volume: 0.08486439195100613,
  height: 0.5662962962962962}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
