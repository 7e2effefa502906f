id: syn-4580
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 915
nodes:
- {id: 0, label: UNLABELED, length: 0.024663472456174628, volume: 0.001124275706996454,
  height: 0.8204365079365079}
- {id: 1, label: ARM_A, length: 0.14445079788453485, volume: 0.07074288679408457,
  height: 0.7546583850931678}
- {id: 2, label: ARM_B, length: 0.17475592592557013, volume: 0.12237308656922942,
  height: 0.842063492063492}
- {id: 3, label: BODY, length: 0.028739172815315607, volume: 0.03537144339704228,
  height: 0.715873015873016}
- {id: 4, label: HEAD, length: 0.08103582317223752, volume: 0.11675170803424716, height: 0.8211233211233211}
- {id: 5, label: BODY_LEGS, length: 0.13199346900678302, volume: 0.3445472628210671,
  height: 0.5476190476190476}
- {id: 6, label: LEG_B, length: 0.20894264378189836, volume: 0.1631929430078699, height: 0.18765664160401008}
- {id: 7, label: LEG_A, length: 0.20541869495748571, volume: 0.14589639366946291,
  height: 0.1828449328449329}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
