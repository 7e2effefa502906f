id: syn-3376
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.057779167292846434, volume: 0.11078751164958062,
  height: 0.644578313253012}
- {id: 1, label: LEG_B, length: 0.239606756300893, volume: 0.22763280521901214, height: 0.27828962910465393}
- {id: 2, label: ARM_B, length: 0.10777560868042929, volume: 0.10467148182665424,
  height: 0.7829499817451626}
- {id: 3, label: LOWBODY, length: 0.014478613359642643, volume: 0.011882572227399813,
  height: 0.7309236947791166}
- {id: 4, label: LEG_A, length: 0.2280616218301078, volume: 0.2413210624417521, height: 0.31982475355969325}
- {id: 5, label: LOWBODY, length: 0.09375316631940141, volume: 0.055335507921714815,
  height: 0.6729138777331547}
- {id: 6, label: BODY, length: 0.014705216392625207, volume: 0.011766076421248835,
  height: 0.7710843373493976}
- {id: 7, label: HEAD, length: 0.0859047079247322, volume: 0.1375815470643057, height: 0.8971441320838912}
- {id: 8, label: LOWARM_A, length: 0.0451978567478977, volume: 0.010892357875116495,
  height: 0.6791610887996431}
- {id: 9, label: ARM_A, length: 0.11273728515142413, volume: 0.08812907735321529,
  height: 0.7519602218397399}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 9]
