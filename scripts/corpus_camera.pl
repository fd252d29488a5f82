#!/usr/bin/perl
# corpus_camera.pl SCENE.pov — the scene's camera as SDL statements for scripts/corpus.sh's
# wrapper, pasted after the scene's include so that its own identifiers resolve. Reads the
# scene's text and the local files it includes (their folder's), comments taken out; finds
# its camera { ... } blocks. Prints, on success, "camera ok[ KIND]" (KIND: the camera's type
# where it is not perspective) and then the SDL, one statement a line, each one of the
# block's items in the block's order, as POV-Ray applies them (location, direction, right,
# up, sky, angle, look_at, rotate, translate, scale), onto POV-Ray's default camera; or
# "camera no: WHY" for what it cannot read (directives that choose the camera's place or
# direction, an item it does not know). A mesh camera is read as POV-Ray's default camera
# (KIND "mesh"); a focal blur is noted in KIND ("focal blur (aperture A)").
# Several blocks (chosen by the scene's #if or #switch, or declared and one used): only
# POV-Ray can tell which it takes, so each used block gets a marker, "#declare Corpus__Cam =
# N;" just after its "{", written into the copy of the scene (or of its local include) in
# place (nothing else of the scene changes), and the SDL is a #switch on Corpus__Cam. A
# camera "camera { Name ... }" of a declared camera takes that one's items first.
# A block's own items are evaluated where it stands: in the copy of a scene or local
# include, each block starts with "#declare Corpus__E<N>_<I> = (its item's expression);"
# and the SDL reads those, so names the scene declares with #local (gone once its
# include ends) or changes after the camera still give the camera's values.
use strict;
use warnings;
use File::Basename;

my $scene = shift or die "usage: corpus_camera.pl SCENE.pov\n";
my $dir = dirname($scene);

sub strip {   # comments and strings blanked, their length kept (offsets stay the file's)
    my ($t) = @_;
    $t =~ s{//[^\n]*|/\*.*?\*/|"(?:[^"\\\n]|\\.)*"}{ my $m = $&; $m =~ /^"/ ? '"' . (' ' x (length($m) - 2)) . '"' : ($m =~ tr/\n/ /cr) }gse;
    return $t;
}
sub slurp { my ($f) = @_; open(my $h, '<', $f) or return undef; local $/; my $t = <$h>; close $h; return $t; }
sub refuse { print "camera no: $_[0]\n"; exit 0; }

my $main = slurp($scene);
defined $main or refuse("cannot read the scene");
my $version = ($main =~ /#\s*version\s+([0-9.]+)/) ? $1 : 3.7;
# The scene and the files it includes (beside the scene, else POV-Ray's own include folder,
# $INC), one level deep: a camera may come from one (stdcam.inc).
my @texts = ({name => "scene", path => $scene, text => $main, local => 1});
my $inc = $ENV{INC} // "/usr/share/povray-3.7/include";
while ($main =~ /#\s*include\s+"([^"]+)"/g) {
    my $local = -f "$dir/$1";
    my $f = $local ? "$dir/$1" : "$inc/$1";
    next unless -f $f;
    my $t = slurp($f);
    push @texts, {name => $1, path => $f, text => $t, local => $local} if defined $t;
}
my (@blocks, %declared);
for my $tx (@texts) {
    my $t = strip($tx->{text});
    while ($t =~ /\bcamera\s*\{/g) {
        my $start = pos($t);
        my ($depth, $i) = (1, $start);
        while ($i < length($t) && $depth > 0) {
            my $c = substr($t, $i, 1);
            $depth++ if $c eq '{';
            $depth-- if $c eq '}';
            $i++;
        }
        my $pre = substr($t, 0, $start);
        my $b = {tx => $tx, start => $start, body => substr($t, $start, $i - $start - 1)};
        if ($pre =~ /#\s*(?:declare|local)\s+(\w+)\s*=\s*camera\s*\{\z/) { $declared{$1} = $b; }
        else { push @blocks, $b; }
    }
}
# A lone declared camera never used by a camera block: POV-Ray's default camera.
if (!@blocks) { print "camera ok\n"; exit 0; }

# items BODY: the block's items [keyword, expression], its kind, after its declared camera's;
# how many of them came from the declared camera.
sub items {
    my ($body, $seen) = @_;
    $body =~ s/^\s+|\s+$//g;
    $body =~ s/#(?!\s*[A-Za-z_])//g;   # a stray '#' (image_size.pov) is no directive
    # A mesh camera: its rays leave from a mesh's faces, no point or direction of its own
    # that a wrapper could read: POV-Ray's default camera stands for it (kind "mesh").
    return ([], "mesh", 0) if $body =~ /\bmesh_camera\b/;
    $body = undirect($body);
    my @pre;
    my $kind = "";
    if ($body =~ /^([A-Za-z_]\w*)/ && $declared{$1}) {
        my $n = $1;
        refuse("camera $n declared from itself") if $seen->{$n}++;
        my ($it, $k) = (items($declared{$n}{body}, $seen))[0, 1];
        @pre = @$it; $kind = $k;
        $body = substr($body, length($n));
        $body =~ s/^\s+//;
    }
    if ($body =~ s/^(perspective|orthographic|fisheye|ultra_wide_angle|omnimax|panoramic|spherical|cylinder\s*[0-9]+)\b\s*//) {
        $kind = $1 eq "perspective" ? "" : ($1 =~ s/\s+//gr);
    }
    my @kw = qw(location direction right up sky angle look_at rotate translate scale matrix transform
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
            refuse("a camera starting with '$w' (a camera declared where this script does not look?)") if !$cur;
            $cur->[1] .= $w; $i += length($w); next;
        }
        $depth++ if $c =~ /[<({\[]/;
        $depth-- if $c =~ /[>)}\]]/ && $depth > 0;
        refuse("cannot read the camera block near '" . substr($body, $i, 20) . "'") if !$cur && $c !~ /\s/;
        $cur->[1] .= $c if $cur;
        $i++;
    }
    push @items, $cur if $cur;
    # focal blur (an aperture that is not a literal 0): its rays leave from across the
    # aperture, not from the camera's location
    my @ap = grep { $_->[0] eq "aperture" && $_->[1] !~ /^\s*0*\.?0*\s*$/ } @items;
    $kind = join(" ", grep { $_ ne "" } $kind, "focal blur (aperture " . ($ap[-1][1] =~ s/^\s+|\s+$//gr) . ")") if @ap;
    return ([@pre, @items], $kind, scalar @pre);
}

# undirect BODY: BODY without its directives where they choose only what the wrapper does
# not read (focal blur's items, #debug): chess2.pov's "#if (...) aperture 2.25 #end" and
# "#switch ... #case ... blur_samples 37 ... #break ... #end". Items inside a directive are
# taken (a focal blur that may be off is noted as one); a camera item (location, look_at, a
# transform...) inside one, or #declare, #while, #macro, refuses.
sub undirect {
    my ($body) = @_;
    return $body unless $body =~ /#/;
    my ($out, $depth) = ("", 0);
    my $i = 0;
    while ($i < length($body)) {
        my $rest = substr($body, $i);
        if ($rest =~ /^#\s*(if|ifdef|ifndef|switch|case|range|else|elseif|break|end|debug)\b/) {
            my $d = $1;
            my $len = length($&);
            $depth++ if $d =~ /^(if|ifdef|ifndef|switch)$/;
            $depth-- if $d eq "end";
            # its parenthesised condition (or #debug's string, blanked by strip)
            if ($d =~ /^(if|ifdef|ifndef|switch|case|range|elseif)$/ && substr($body, $i + $len) =~ /^\s*\(/) {
                my $j = $i + $len + length($&);
                my $p = 1;
                while ($j < length($body) && $p > 0) { my $c = substr($body, $j++, 1); $p++ if $c eq '('; $p-- if $c eq ')'; }
                $len = $j - $i;
            } elsif ($d eq "debug" && substr($body, $i + $len) =~ /^\s*"[^"]*"/) {
                $len += length($&);
            }
            $out .= " ";
            $i += $len;
            next;
        }
        refuse("directives (#declare, #while, ...) inside the camera block") if $rest =~ /^#/;
        if ($depth > 0 && $rest =~ /^(location|direction|right|up|sky|angle|look_at|rotate|translate|scale|matrix|transform)\b/
            && ($i == 0 || substr($body, $i - 1, 1) !~ /\w/)) {
            refuse("a directive (#if, #switch) choosing the camera's '$1'");
        }
        $out .= substr($body, $i, 1);
        $i++;
    }
    return $out;
}

# capture BLOCK N ITEMS NPRE: the block's own items (after NPRE from a declared camera) read
# from "#declare Corpus__E<N>_<I>" declarations made at the block's start (BLOCK's decl),
# where the block is in a local file; matrix and transform, and the focal blur's items,
# stay as written.
sub capture {
    my ($b, $n, $items, $npre) = @_;
    my ($decl, @out) = ("");
    for my $i (0 .. $#$items) {
        my ($k, $e) = @{$items->[$i]};
        my $v = $e =~ s/^\s+|\s+$//gr;
        $v =~ s/\s+/ /g;
        $v =~ s/\s*,.*// if $k eq "angle";   # a spherical camera's "angle H, V": its H
        if ($i < $npre || !$b->{tx}{local} || $v eq "" ||
            $k =~ /^(matrix|transform|focal_point|aperture|blur_samples|confidence|variance|normal)$/) {
            push @out, $items->[$i];
            next;
        }
        my $name = "Corpus__E${n}_" . ($i + 1);
        $decl .= "#declare $name = ($v); ";
        push @out, [$k, $name];
    }
    $b->{decl} = $decl;
    return \@out;
}

# mark BLOCKS: each block's declarations (and with several, "#declare Corpus__Cam = N;")
# written at its start into the scene's copy or its local include's.
sub mark {
    my ($several, @bl) = @_;
    my %bytext;
    push @{$bytext{$_->{tx}{path}}}, $_ for grep { $_->{tx}{local} } @bl;
    for my $path (keys %bytext) {
        my $t = $bytext{$path}[0]{tx}{text};
        for my $b (sort { $b->{start} <=> $a->{start} } @{$bytext{$path}}) {
            my $text = ($several ? " #declare Corpus__Cam = $b->{num};" : "") . " $b->{decl}";
            substr($t, $b->{start}, 0) = $text if $text =~ /\S/;
        }
        open(my $h, '>', $path) or refuse("cannot mark the camera blocks in $path");
        print $h $t;
        close $h or refuse("cannot mark the camera blocks in $path");
    }
}

# sdl ITEMS: the statements, as POV-Ray 3.7 applies them (a scene at #version 3.5 or later
# takes the block's last location, direction, up, right, sky, angle and look_at, then
# angle, then look_at, then the transforms in their order; before 3.5, each item as it comes).
sub sdl {
    my ($items) = @_;
    my (%last, @trans, @seq);
    for my $it (@$items) {
        my ($k, $e) = @$it;
        $e =~ s/^\s+|\s+$//g;
        $e =~ s/\s+/ /g;
        next if $k =~ /^(focal_point|aperture|blur_samples|confidence|variance|normal)$/;
        refuse("'$k' without a value") if $e eq "";
        $e =~ s/\s*,.*// if $k eq "angle";   # a spherical camera's "angle H, V": its H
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
            matrix => "Corpus__Transform(transform { matrix $e })",
            transform => "Corpus__Transform(transform { $e })",
        );
        push @seq, $sdl{$k};
        if ($k =~ /^(rotate|translate|scale|matrix|transform)$/) { push @trans, $sdl{$k}; } else { $last{$k} = $sdl{$k}; }
    }
    return @seq if $version < 3.5;
    return ((grep { defined } map { $last{$_} } qw(location direction up right sky angle look_at)), @trans);
}

$blocks[$_ - 1]{num} = $_ for 1 .. @blocks;
if (@blocks == 1) {
    my ($it, $kind, $npre) = items($blocks[0]{body}, {});
    my @s = sdl(capture($blocks[0], 1, $it, $npre));
    mark(0, @blocks);
    print "camera ok", ($kind ne "" ? " $kind" : ""), "\n", map { "$_\n" } @s;
    exit 0;
}
# Several: every block read first (nothing is marked if one cannot be), then the markers.
my (@out, %kinds);
for my $n (1 .. @blocks) {
    my ($it, $kind, $npre) = items($blocks[$n - 1]{body}, {});
    refuse("several camera blocks, one in POV-Ray's include folder ($blocks[$n - 1]{tx}{name})") if !$blocks[$n - 1]{tx}{local};
    $kinds{$kind eq "" ? "perspective" : $kind}++;
    push @out, "#case ($n)", sdl(capture($blocks[$n - 1], $n, $it, $npre)), "#break";
}
mark(1, @blocks);
my @k = sort keys %kinds;
my $kind = (@k == 1 && $k[0] eq "perspective") ? "" : " " . join(",", @k);
print "camera ok$kind\n", "#ifdef (Corpus__Cam) #switch (Corpus__Cam)\n", map({ "$_\n" } @out), "#end #end\n";
