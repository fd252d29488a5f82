#!/usr/bin/perl
# corpus_camera.pl SCENE.pov — the scene's camera as SDL statements for scripts/corpus.sh's
# wrapper, pasted after the scene's include so that its own identifiers resolve. Reads the
# scene's text and the local files it includes (their folder's), comments taken out; finds
# its camera { ... } blocks. Prints, on success, "camera ok" and then one statement a line,
# each one of the block's items in the block's order, as POV-Ray applies them (location,
# direction, right, up, sky, angle, look_at, rotate, translate, scale), onto POV-Ray's
# default camera (Corpus__Camera_Default); or "camera no: WHY" for what it cannot read: no
# block or several, a declared camera, a camera that is not perspective, a matrix or
# transform, or an item it does not know.
use strict;
use warnings;
use File::Basename;

my $scene = shift or die "usage: corpus_camera.pl SCENE.pov\n";
my $dir = dirname($scene);

sub strip {   # comments and strings out (strings become "")
    my ($t) = @_;
    $t =~ s{//[^\n]*|/\*.*?\*/|"(?:[^"\\\n]|\\.)*"}{ my $m = $&; $m =~ /^"/ ? '""' : ' ' }gse;
    return $t;
}
sub slurp { my ($f) = @_; open(my $h, '<', $f) or return undef; local $/; my $t = <$h>; close $h; return $t; }

my $main = slurp($scene);
defined $main or do { print "camera no: cannot read the scene\n"; exit 0; };
my @texts = (["scene", strip($main)]);
# Included files (beside the scene, else POV-Ray's own include folder, $INC), one level
# deep, also searched: a camera may come from one (stdcam.inc).
my $inc = $ENV{INC} // "/usr/share/povray-3.7/include";
while ($main =~ /#\s*include\s+"([^"]+)"/g) {
    my $f = -f "$dir/$1" ? "$dir/$1" : "$inc/$1";
    next unless -f $f;
    my $t = slurp($f);
    push @texts, [$1, strip($t)] if defined $t;
}
my @blocks;
for my $pair (@texts) {
    my ($name, $t) = @$pair;
    while ($t =~ /\bcamera\s*\{/g) {
        my $start = pos($t);
        my ($depth, $i) = (1, $start);
        while ($i < length($t) && $depth > 0) {
            my $c = substr($t, $i, 1);
            $depth++ if $c eq '{';
            $depth-- if $c eq '}';
            $i++;
        }
        # A camera declared (#declare Name = camera {...}) counts as a block.
        my $pre = substr($t, 0, $start);
        my $declared = $pre =~ /#\s*(?:declare|local)\s+\w+\s*=\s*camera\s*\{\z/;
        push @blocks, { file => $name, body => substr($t, $start, $i - $start - 1), declared => $declared };
    }
}
if (!@blocks) {
    print "camera ok\n";   # POV-Ray's default camera
    exit 0;
}
if (@blocks > 1) {
    my %f = map { $_->{file} => 1 } @blocks;
    printf "camera no: %d camera blocks (%s)\n", scalar(@blocks), join(", ", sort keys %f);
    exit 0;
}
my $b = $blocks[0];
if ($b->{declared}) { print "camera no: a declared camera (#declare ... = camera)\n"; exit 0; }
my $body = $b->{body};
$body =~ s/^\s+|\s+$//g;
if ($body =~ /#/) { print "camera no: directives (#if, #declare, ...) inside the camera block\n"; exit 0; }
my $other = qr/orthographic|fisheye|ultra_wide_angle|omnimax|panoramic|cylinder|spherical|mesh_camera/;
if ($body =~ /\b($other)\b/) { print "camera no: not a perspective camera ($1)\n"; exit 0; }
if ($body =~ /\b(matrix|transform)\b/) { print "camera no: a camera $1\n"; exit 0; }
$body =~ s/^perspective\b\s*//;
# Items at depth 0: a keyword, then its expression up to the next keyword.
my @kw = qw(location direction right up sky angle look_at rotate translate scale
            focal_point aperture blur_samples confidence variance normal);
my %kw = map { $_ => 1 } @kw;
my (@items, $cur);
my $depth = 0;
my $i = 0;
while ($i < length($body)) {
    my $c = substr($body, $i, 1);
    if ($depth == 0 && substr($body, $i) =~ /^([A-Za-z_]\w*)/ && ($i == 0 || substr($body, $i - 1, 1) !~ /\w/)) {
        my $w = $1;
        if ($kw{$w}) { push @items, $cur if $cur; $cur = [$w, ""]; $i += length($w); next; }
        if (!$cur) { print "camera no: a camera starting with '$w' (a declared camera?)\n"; exit 0; }
        $cur->[1] .= $w; $i += length($w); next;
    }
    $depth++ if $c =~ /[<({\[]/;
    $depth-- if $c =~ /[>)}\]]/ && $depth > 0;
    if (!$cur) { print "camera no: cannot read the camera block near '" . substr($body, $i, 20) . "'\n"; exit 0; }
    $cur->[1] .= $c;
    $i++;
}
push @items, $cur if $cur;
# POV-Ray 3.7 (a scene at #version 3.5 or later) takes the block's last location, direction,
# up, right, sky, angle and look_at, then applies angle, then look_at, then the transforms
# in their order; before 3.5, each item as it comes.
my $version = ($main =~ /#\s*version\s+([0-9.]+)/) ? $1 : 3.7;
my (%last, @trans, @seq);
for my $it (@items) {
    my ($k, $e) = @$it;
    $e =~ s/^\s+|\s+$//g;
    $e =~ s/\s+/ /g;
    next if $k =~ /^(focal_point|aperture|blur_samples|confidence|variance|normal)$/;
    if ($e eq "") { print "camera no: '$k' without a value\n"; exit 0; }
    my %sdl = (
        location => "#declare Corpus__Loc = ($e) + <0, 0, 0>;",
        direction => "#declare Corpus__Dir = ($e) + <0, 0, 0>;",
        right => "#declare Corpus__Right = ($e) + <0, 0, 0>;",
        up => "#declare Corpus__Up = ($e) + <0, 0, 0>;",
        sky => "#declare Corpus__Sky = ($e) + <0, 0, 0>;",
        angle => "Corpus__Angle($e)",
        look_at => "Corpus__Look_At(($e) + <0, 0, 0>)",
        rotate => "Corpus__Rotate(($e) + <0, 0, 0>)",
        translate => "#declare Corpus__Loc = Corpus__Loc + ($e);",
        scale => "Corpus__Scale(($e) + <0, 0, 0>)",
    );
    push @seq, $sdl{$k};
    if ($k =~ /^(rotate|translate|scale)$/) { push @trans, $sdl{$k}; } else { $last{$k} = $sdl{$k}; }
}
my @out;
if ($version < 3.5) { @out = @seq; }
else { @out = ((grep { defined } map { $last{$_} } qw(location direction up right sky angle look_at)), @trans); }
print "camera ok\n", map { "$_\n" } @out;
