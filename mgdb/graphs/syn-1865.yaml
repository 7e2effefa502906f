id: syn-1865
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.10187916455797912, volume: 0.09075567222951433,
  height: 0.6875}
- {id: 1, label: UNLABELED, length: 0.03329683097044451, volume: 0.002906431651978249,
  height: 0.6714975845410629}
- {id: 2, label: UNLABELED, length: 0.023288834496814563, volume: 0.0015000937558597412,
  height: 0.7028985507246377}
- {id: 3, label: LEG_B, length: 0.2718817206739183, volume: 0.24057753609600602, height: 0.25615366919714744}
- {id: 4, label: BODY, length: 0.07731615430346821, volume: 0.1269454340896306, height: 0.6307798481711526}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.09655378446952968, volume: 0.2058878679917495,
  height: 0.8760064412238326}
- {id: 6, label: ARM_A, length: 0.13563609128248688, volume: 0.09403712732045753,
  height: 0.6853002070393376}
- {id: 7, label: LEG_A, length: 0.2601474192453587, volume: 0.23738983686480405, height: 0.2734069473199908}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
