id: syn-3004
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.09542801423969201, volume: 0.08462942679810148,
  height: 0.8224932249322493}
- {id: 1, label: HEAD_UPARM, length: 0.08817294297394375, volume: 0.15837897042716317,
  height: 0.8963414634146342}
- {id: 2, label: LOWBODY, length: 0.07233738556837344, volume: 0.16166484118291344,
  height: 0.6646341463414634}
- {id: 3, label: LEG_B, length: 0.2453884974170793, volume: 0.2265060240963855, height: 0.25954901058444546}
- {id: 4, label: BODY, length: 0.018842697271138964, volume: 0.020153340635268344,
  height: 0.774390243902439}
- {id: 5, label: ARM_A, length: 0.11789463464084486, volume: 0.1039795545819642, height: 0.8605514316012726}
- {id: 6, label: LEG_A, length: 0.24032174372624393, volume: 0.2278203723986856, height: 0.33919455473624494}
- {id: 7, label: UNLABELED, length: 0.02595908194528646, volume: 0.0014603870025556773,
  height: 0.8991869918699187}
- {id: 8, label: UNLABELED, length: 0.020273178532893215, volume: 0.0025556772544724346,
  height: 0.8922764227642277}
- {id: 9, label: UNLABELED, length: 0.02305210947904079, volume: 0.004454180357794815,
  height: 0.91869918699187}
- {id: 10, label: UNLABELED, length: 0.025491476659492186, volume: 0.004965315808689302,
  height: 0.9243902439024392}
- {id: 11, label: UNLABELED, length: 0.026838237545971234, volume: 0.0034319094560058415,
  height: 0.9162601626016261}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [0, 8]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [5, 10]
- [5, 11]
- [7, 8]
- [7, 9]
- [7, 11]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
