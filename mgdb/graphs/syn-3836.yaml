id: syn-3836
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2580
nodes:
- {id: 0, label: ARM_B, length: 0.12252892726687901, volume: 0.11256345177664975,
  height: 0.7038239538239539}
- {id: 1, label: BODY_LEGS, length: 0.19381338245663798, volume: 0.4368020304568528,
  height: 0.5586383313656041}
- {id: 2, label: LEG_B, length: 0.19090758797465918, volume: 0.10050761421319797,
  height: 0.15877670716380388}
- {id: 3, label: HEAD_UPARM, length: 0.11406887167184547, volume: 0.16878172588832488,
  height: 0.8892496392496391}
- {id: 4, label: LEG_A, length: 0.2044737388086827, volume: 0.10469543147208121, height: 0.15381493506493504}
- {id: 5, label: ARM_A, length: 0.12464394116563739, volume: 0.07385786802030456,
  height: 0.6893939393939394}
- {id: 6, label: UNLABELED, length: 0.026277315997944983, volume: 0.0017766497461928932,
  height: 0.587012987012987}
- {id: 7, label: UNLABELED, length: 0.023286234657713265, volume: 0.0010152284263959391,
  height: 0.5649350649350648}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
