id: syn-4581
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2715
nodes:
- {id: 0, label: LOWARM_A, length: 0.06430925312535622, volume: 0.06315240083507306,
  height: 0.6773367477592829}
- {id: 1, label: BODY_ARM, length: 0.06768343220819119, volume: 0.13935281837160754,
  height: 0.74037558685446}
- {id: 2, label: BODY, length: 0.06290745754647921, volume: 0.12900139178844816, height: 0.6126760563380281}
- {id: 3, label: HEAD_UPARM, length: 0.09511068612213469, volume: 0.15344467640918583,
  height: 0.9081153588195842}
- {id: 4, label: ARM_A, length: 0.19043376318734384, volume: 0.08063674321503132,
  height: 0.8678490697270043}
- {id: 5, label: LEG_A, length: 0.2577412121748847, volume: 0.22268615170494088, height: 0.26863620748883543}
- {id: 6, label: LEG_B, length: 0.2618141956356102, volume: 0.2117258176757133, height: 0.26156941649899396}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
