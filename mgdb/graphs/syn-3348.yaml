id: syn-3348
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.1998116766872199, volume: 0.26913492346030615, height: 0.2956286084599976}
- {id: 1, label: ARM_B, length: 0.16936797726811112, volume: 0.0968316126735493, height: 0.9094202898550722}
- {id: 2, label: LOWBODY, length: 0.05604848352803621, volume: 0.13219413789011508,
  height: 0.6374953548866592}
- {id: 3, label: BODY, length: 0.05730641857160803, volume: 0.02942921561647087, height: 0.7624223602484473}
- {id: 4, label: HEAD, length: 0.11626039743858187, volume: 0.12092084964993471, height: 0.8799033816425121}
- {id: 5, label: LEG_A, length: 0.20904202158961152, volume: 0.2668802658122701, height: 0.24081075404326807}
- {id: 6, label: ARM_A, length: 0.060200024996728725, volume: 0.06330841343301294,
  height: 0.8017310789049922}
- {id: 7, label: LOWARM_A, length: 0.07077154671374787, volume: 0.01762192951228195,
  height: 0.9201477692526286}
- {id: 8, label: UNLABELED, length: 0.019058623090645772, volume: 0.0009493295360151892,
  height: 0.9507246376811597}
- {id: 9, label: UNLABELED, length: 0.011702269162526495, volume: 0.00029666548000474666,
  height: 0.9565217391304349}
- {id: 10, label: UNLABELED, length: 0.011702269162526499, volume: 0.0016613266880265809,
  height: 0.9565217391304349}
- {id: 11, label: UNLABELED, length: 0.01872829179065584, volume: 0.0007713302480123412,
  height: 0.936231884057971}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
- [7, 8]
- [7, 10]
- [8, 10]
- [9, 10]
- [9, 11]
- [10, 11]
