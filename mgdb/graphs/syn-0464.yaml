id: syn-0464
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16729945539604926, volume: 0.11223147742218324,
  height: 0.656280428432327}
- {id: 1, label: LOWBODY, length: 0.10605108797179685, volume: 0.26808417360806663,
  height: 0.6261134552273793}
- {id: 2, label: BODY, length: 0.02110857822376998, volume: 0.02137220517316966, height: 0.7531645569620252}
- {id: 3, label: LEG_B, length: 0.2424249320518929, volume: 0.19618588338448048, height: 0.2557373675002573}
- {id: 4, label: HEAD, length: 0.075294277464127, volume: 0.1183691363437089, height: 0.8481012658227847}
- {id: 5, label: ARM_A, length: 0.14789292646010843, volume: 0.0781455501972819, height: 0.8820483314154199}
- {id: 6, label: LEG_A, length: 0.23992874243225565, volume: 0.20561157387110915,
  height: 0.25326746938355454}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
