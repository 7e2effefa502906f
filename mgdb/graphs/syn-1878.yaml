id: syn-1878
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19807986536743422, volume: 0.16779916949792376,
  height: 0.7228571428571428}
- {id: 1, label: LEG_B, length: 0.20281236278251924, volume: 0.20281238203095509,
  height: 0.2935042735042735}
- {id: 2, label: BODY, length: 0.07270464441317678, volume: 0.14807474518686298, height: 0.6604166666666668}
- {id: 3, label: HEAD, length: 0.07604652758465451, volume: 0.1180634201585504, height: 0.892549019607843}
- {id: 4, label: LOWBODY, length: 0.014522497907954563, volume: 0.01198565496413741,
  height: 0.5444444444444444}
- {id: 5, label: ARM_A, length: 0.19874797597214336, volume: 0.16430728576821443,
  height: 0.7215238095238096}
- {id: 6, label: LEG_A, length: 0.2370861259721173, volume: 0.18695734239335599, height: 0.24414814814814803}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
