id: syn-2150
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16795905717081028, volume: 0.08255048450329167,
  height: 0.6600221483942413}
- {id: 1, label: HEAD, length: 0.06397049426569747, volume: 0.11561506028552405, height: 0.8133571854502085}
- {id: 2, label: BODY, length: 0.01923364034058862, volume: 0.016865152747984318,
  height: 0.7160852713178295}
- {id: 3, label: LOWBODY, length: 0.09210497602815178, volume: 0.23381906945780012,
  height: 0.5987352101183191}
- {id: 4, label: LEG_B, length: 0.22559058806398946, volume: 0.21125822915896145,
  height: 0.2387244538407328}
- {id: 5, label: ARM_A, length: 0.16918441203166792, volume: 0.11857385901324062,
  height: 0.8528468323977545}
- {id: 6, label: LEG_A, length: 0.22105583325890754, volume: 0.2186552259782528, height: 0.23445305770887154}
- {id: 7, label: UNLABELED, length: 0.016917054065294496, volume: 0.0008136696501220503,
  height: 0.9709302325581395}
- {id: 8, label: UNLABELED, length: 0.02398394477489239, volume: 0.001849249204822842,
  height: 0.9906976744186048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
