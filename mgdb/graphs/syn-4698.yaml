id: syn-4698
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 645
nodes:
- {id: 0, label: UNLABELED, length: 0.024094595971072785, volume: 0.00029093024947268893,
  height: 0.9872549019607842}
- {id: 1, label: ARM_A, length: 0.16418814404200643, volume: 0.08284238853734817,
  height: 0.8915483434753211}
- {id: 2, label: LEG_A, length: 0.18028953388739907, volume: 0.1076441923048949, height: 0.17320261437908502}
- {id: 3, label: LEG_B, length: 0.18498153812334794, volume: 0.11899047203432978,
  height: 0.17385620915032687}
- {id: 4, label: BODY_LEGS, length: 0.1616770559211586, volume: 0.4390137464542876,
  height: 0.5766946778711485}
- {id: 5, label: BODY, length: 0.021225602688495167, volume: 0.018474070841515748,
  height: 0.8058823529411763}
- {id: 6, label: HEAD, length: 0.06523694563054715, volume: 0.11171721579751255, height: 0.9052790346907994}
- {id: 7, label: ARM_B, length: 0.19830658373597287, volume: 0.1210269837806386, height: 0.887282913165266}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
