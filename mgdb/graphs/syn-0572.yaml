id: syn-0572
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17706571917916256, volume: 0.09993240198287517,
  height: 0.8708414872798436}
- {id: 1, label: LEG_B, length: 0.23167640001657663, volume: 0.23974763406940064,
  height: 0.40367765025299274}
- {id: 2, label: BODY, length: 0.07188646302371471, volume: 0.18048670572329878, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.08462390960755226, volume: 0.11908517350157728, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.2615423674214762, volume: 0.2620549797205948, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.17320514075151772, volume: 0.09869310500225326,
  height: 0.8703522504892368}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
