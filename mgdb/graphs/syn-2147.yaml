id: syn-2147
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16178738491792485, volume: 0.0935312668256288, height: 0.7524038461538463}
- {id: 1, label: HEAD, length: 0.08206656442715196, volume: 0.1124528882393662, height: 0.9096153846153848}
- {id: 2, label: UNLABELED, length: 0.036820369335985315, volume: 0.006307207137912468,
  height: 0.9494505494505495}
- {id: 3, label: ARM_A, length: 0.06608014475269922, volume: 0.03861241442965926,
  height: 0.9313609467455621}
- {id: 4, label: LOWBODY, length: 0.07828262564842509, volume: 0.18944696561802937,
  height: 0.6541666666666668}
- {id: 5, label: LEG_B, length: 0.20831772932019235, volume: 0.23844319667717867,
  height: 0.26705128205128204}
- {id: 6, label: BODY, length: 0.022547779253496048, volume: 0.018460118452426736,
  height: 0.8192307692307693}
- {id: 7, label: LEG_A, length: 0.21460427472224286, volume: 0.25167294823475117,
  height: 0.2811396011396013}
- {id: 8, label: LOWBODY, length: 0.02374725943579253, volume: 0.01853703561264518,
  height: 0.8769230769230769}
- {id: 9, label: ARM_B, length: 0.10574586818608987, volume: 0.032535958772402125,
  height: 0.9698996655518392}
edges:
- [0, 1]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 8]
- [2, 9]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [6, 8]
- [8, 9]
