# Thirty Crazyflies in the lab on two Crazyradios, fifteen each (radio://0/80/2M/E7E7E7E701..0F and
# radio://1/80/2M/E7E7E7E710..1E), tracked by Motive as cf1..cf30 on a 6 x 5 grid 0.6 m apart. With several vehicles
# per radio the radio bridge switches each dongle's address per packet, gives a silent vehicle's packet up after
# 3 transmissions, and broadcasts the poses packed two to a packet (pose_broadcast). The bridge drives both dongles from
# one thread: the second adds a radio, not exchanges per second. Edit the Motive PC's address, then:
#   pogo fleet generate deploy/fleets/lab_30.yaml --out lab_30.launch.yaml && pogo launch lab_30.launch.yaml
fleet: lab-30
vehicles:
  count: 30
  first_id: 1
  rigid_body_name: "cf{id}"
layout:
  columns: 6
  spacing_m: 0.6
  origin_m: [-1.5, -1.2, 0.1]
  stand_offset_m: [0.0, -0.3]  # each vehicle's stand, from its spot: it starts and lands there
arena:
  margin_m: 0.5
  max_height_m: 2.0
radio:
  link: crazyradio
  address_base: E7E7E7E701
  channel: 80
  rate: 2M
  first_device: 0
  vehicles_per_radio: 15
  emulators: 1
mocap:
  server_address: 192.168.1.100
