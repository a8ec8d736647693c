# Sourced by the multi-host tests, inside a user and network namespace of their own (unshare --user --map-root-user
# --net: no interface but loopback, no route to anything outside): hosts as network namespaces on one bridge, with
# addresses the test chooses. Nothing here touches the machine's own interfaces.
#   add_host NAME ADDRESS       a network namespace held open by a sleeping process, joined to the bridge by a veth
#                               pair (veth-NAME outside, eth0 inside) with ADDRESS/24 on eth0
#   add_wired_host NAME ADDRESS SETTINGS   the same, but the link is wire.py (delay and loss in user space, set by
#                               writing "DELAY_MS LOSS_PERCENT" to the file SETTINGS: this kernel has no netem)
#   on NAME CMD...              runs CMD in that host's network namespace
#   link NAME up|down           the host's link to the bridge
host_pids=()
declare -A host_pid

[ "$(ip -o link show | grep -vc ': lo:')" -eq 0 ] || { echo "netns_hosts: not in a network namespace of its own" >&2; exit 1; }
ip link set lo up
ip link add br0 type bridge
ip link set br0 up

new_namespace() {  # new_namespace NAME: the host's namespace, held open by a sleeping process
  unshare --net sleep infinity &
  local pid=$!
  host_pids+=("$pid")
  host_pid[$1]=$pid
  # The namespace exists once the child has unshared: wait for its net namespace to differ from ours.
  for _ in $(seq 50); do [ "$(readlink /proc/$pid/ns/net)" != "$(readlink /proc/self/ns/net)" ] && break; sleep 0.02; done
}

address_host() {  # address_host NAME ADDRESS: eth0 (made by the caller) up with the address, and the outer end on the bridge
  ip link set "veth-$1" master br0 up
  nsenter --net=/proc/${host_pid[$1]}/ns/net sh -c "ip link set lo up && ip addr add $2/24 dev eth0 && ip link set eth0 up"
}

add_host() {
  new_namespace "$1"
  ip link add "veth-$1" type veth peer name eth0 netns "${host_pid[$1]}"
  address_host "$1" "$2"
}

add_wired_host() {
  new_namespace "$1"
  python3 "$(dirname "${BASH_SOURCE[0]}")/wire.py" /proc/${host_pid[$1]}/ns/net /proc/$$/ns/net eth0 "veth-$1" "$3" >"$3.log" 2>&1 &
  host_pids+=($!)
  for _ in $(seq 100); do grep -q "wire up" "$3.log" 2>/dev/null && break; sleep 0.05; done
  grep -q "wire up" "$3.log" || { echo "netns_hosts: wire.py did not start: $(cat "$3.log")" >&2; exit 1; }
  address_host "$1" "$2"
}

on() {
  local name="$1"; shift
  nsenter --net=/proc/${host_pid[$name]}/ns/net "$@"
}

link() { ip link set "veth-$1" "$2"; }

stop_hosts() { for p in "${host_pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
