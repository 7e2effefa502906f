id: syn-1033
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.09486227084076844, volume: 0.09102764736567553,
  height: 0.6945628997867802}
- {id: 1, label: BODY, length: 0.08212451141137864, volume: 0.12050078247261346, height: 0.6212686567164178}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.11244209475924749, volume: 0.22448269866110243,
  height: 0.8718905472636816}
- {id: 3, label: LEG_B, length: 0.3141537638799122, volume: 0.2424795687706486, height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.10718678483254958, volume: 0.099113197704747, height: 0.6980099502487561}
- {id: 5, label: LEG_A, length: 0.2892305742761437, volume: 0.222396105025213, height: 0.2761194029850746}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
