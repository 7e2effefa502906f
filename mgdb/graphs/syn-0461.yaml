id: syn-0461
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2561820657098703, volume: 0.2549385425812116, height: 0.23662280701754385}
- {id: 1, label: LOWBODY, length: 0.0754870289661578, volume: 0.17460491659350308,
  height: 0.5651147098515519}
- {id: 2, label: ARM_B, length: 0.1532986531556582, volume: 0.09613696224758561, height: 0.8405870445344129}
- {id: 3, label: LEG_A, length: 0.22652379846356008, volume: 0.236062335381914, height: 0.2480881691408007}
- {id: 4, label: BODY, length: 0.018342860640258418, volume: 0.020193151887620723,
  height: 0.6644736842105263}
- {id: 5, label: HEAD, length: 0.07898078467252519, volume: 0.11589113257243196, height: 0.7763157894736842}
- {id: 6, label: ARM_A, length: 0.19118480839197002, volume: 0.10217295873573312,
  height: 0.7733446519524618}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
