id: syn-3455
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.013060735791739752, volume: 0.00042465421014316904,
  height: 0.8945783132530122}
- {id: 1, label: ARM_B, length: 0.1683074190925482, volume: 0.09663916525115261, height: 0.8711512717536815}
- {id: 2, label: UNLABELED, length: 0.01194842824333832, volume: 0.0003639893229798592,
  height: 0.9036144578313253}
- {id: 3, label: LEG_B, length: 0.20004441424777697, volume: 0.24441883038097545,
  height: 0.3978705519753432}
- {id: 4, label: BODY, length: 0.0575926310756215, volume: 0.037794224702742046, height: 0.7783132530120482}
- {id: 5, label: LOWBODY, length: 0.0643813647937794, volume: 0.15651540888133944,
  height: 0.6633593196314671}
- {id: 6, label: HEAD, length: 0.07780297471096438, volume: 0.12175442853676291, height: 0.8909321496512366}
- {id: 7, label: LEG_A, length: 0.2113208338198021, volume: 0.24557146323707832, height: 0.2664776754075124}
- {id: 8, label: ARM_A, length: 0.1705320341893511, volume: 0.09578985683086629, height: 0.8711512717536815}
- {id: 9, label: UNLABELED, length: 0.01194842824333832, volume: 0.00024265954865323945,
  height: 0.9036144578313253}
- {id: 10, label: UNLABELED, length: 0.013060735791739752, volume: 0.0004853190973064789,
  height: 0.8945783132530122}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
