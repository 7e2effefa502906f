id: syn-2602
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16374943516901738, volume: 0.09828426180893877,
  height: 0.706247456247456}
- {id: 1, label: HEAD, length: 0.07419158823270129, volume: 0.10792205041304807, height: 0.8456043956043957}
- {id: 2, label: BODY, length: 0.09796703438861741, volume: 0.21806820588858292, height: 0.6486890302679775}
- {id: 3, label: LEG_B, length: 0.2518879330875976, volume: 0.25375979665325143, height: 0.2693040293040293}
- {id: 4, label: ARM_A, length: 0.17498623383195255, volume: 0.08938784155899172,
  height: 0.9080143993937099}
- {id: 5, label: LEG_A, length: 0.23721777529011365, volume: 0.23257784367718703,
  height: 0.2602141448295294}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
