id: syn-4359
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 660
nodes:
- {id: 0, label: LOWBODY, length: 0.04120829243739526, volume: 0.03701709516758649,
  height: 0.7134502923976608}
- {id: 1, label: LOWBODY, length: 0.012596727735091844, volume: 0.010095571409341768,
  height: 0.7499999999999999}
- {id: 2, label: LEG_A, length: 0.23429074737269717, volume: 0.24538968905640063,
  height: 0.2605080409356725}
- {id: 3, label: LOWBODY, length: 0.05709349876263942, volume: 0.1437609368690268,
  height: 0.6572199730094467}
- {id: 4, label: ARM_A, length: 0.1775146950819241, volume: 0.09395611791627408, height: 0.8452012383900929}
- {id: 5, label: LEG_B, length: 0.23446599804286442, volume: 0.2540045766590389, height: 0.2715484363081615}
- {id: 6, label: BODY, length: 0.011324199819112328, volume: 0.018172028536815186,
  height: 0.7763157894736842}
- {id: 7, label: HEAD, length: 0.08025739179460525, volume: 0.11899313501144165, height: 0.8947368421052632}
- {id: 8, label: ARM_B, length: 0.1512484489536703, volume: 0.07861084937407457, height: 0.8489110707803992}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
