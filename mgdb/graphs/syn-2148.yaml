id: syn-2148
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18629155726125865, volume: 0.1187187336668409, height: 0.5869324473975637}
- {id: 1, label: BODY_LEGS, length: 0.10092167417573557, volume: 0.2809676696781901,
  height: 0.5872093023255816}
- {id: 2, label: HEAD, length: 0.07343051523790496, volume: 0.11954005823937877, height: 0.8081395348837209}
- {id: 3, label: LEG_B, length: 0.21150257896140834, volume: 0.18509669230194878,
  height: 0.2349215352618642}
- {id: 4, label: BODY, length: 0.013364659643836338, volume: 0.016202493840065706,
  height: 0.7196382428940568}
- {id: 5, label: ARM_A, length: 0.15611263860008404, volume: 0.08422310162024937,
  height: 0.8493023255813953}
- {id: 6, label: LEG_A, length: 0.2164875885984692, volume: 0.19293660867617413, height: 0.23265267536396284}
- {id: 7, label: UNLABELED, length: 0.04188878752130295, volume: 0.0023146419771522438,
  height: 0.9900332225913621}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
- [5, 7]
