id: syn-2637
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23556154215131495, volume: 0.23996707141387116,
  height: 0.2668845315904139}
- {id: 1, label: ARM_B, length: 0.15571484189559578, volume: 0.1018728133360774, height: 0.7223799864773498}
- {id: 2, label: LOWBODY, length: 0.06936578078443378, volume: 0.19890924058448242,
  height: 0.659284890426759}
- {id: 3, label: LEG_A, length: 0.2459788816142966, volume: 0.2321465322082733, height: 0.27413984461709207}
- {id: 4, label: BODY, length: 0.021726755085174795, volume: 0.0359127392467586, height: 0.7833333333333334}
- {id: 5, label: HEAD, length: 0.08564052727936518, volume: 0.11247170199629554, height: 0.8990196078431373}
- {id: 6, label: ARM_A, length: 0.16533047241354776, volume: 0.07789668656102079,
  height: 0.940484429065744}
- {id: 7, label: UNLABELED, length: 0.020681198776271077, volume: 0.0008232146532208274,
  height: 0.9931372549019609}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
